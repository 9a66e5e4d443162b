# mocomp::net: the live service over OpenIGTLink (`mocomp serve`, `mocomp stream`): the messages,
# the tracker that answers them with the EKF of core, the TCP server and a client. core and
# OpenIGTLink only.
mocomp_add_library(net
  SOURCES
    src/igtl_client.cc
    src/igtl_messages.cc
    src/live_tracker.cc
    src/tracking_server.cc
  PUBLIC_DEPS mocomp::core
  PRIVATE_DEPS mocomp_openigtlink)
