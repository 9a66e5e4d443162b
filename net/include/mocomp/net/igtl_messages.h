#ifndef MOCOMP_NET_IGTL_MESSAGES_H_
#define MOCOMP_NET_IGTL_MESSAGES_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mocomp/core/frames.h"
#include "mocomp/core/sensor_samples.h"

namespace mocomp::net {

// The OpenIGTLink messages of the live service (header version 1, big endian, a CRC-64 of the
// body in the header), as the protocol of `mocomp serve` fixes them:
//
//   in   SENSOR    "Imu"      6 float64: wx wy wz (rad/s) ax ay az (m/s^2), in U
//   in   POINT     "Markers"  one point per visible target marker: name = its index ("0"..),
//                             position in W in millimetres, the diameter field = quality [0, 1]
//   out  TRANSFORM "Target"   W_T_O, translation in millimetres
//   out  STRING    "NoEstimate", "Status"
//
// Every header's time stamp is the sample's time on one clock for both streams (as t_ns in a
// session folder: the IMU sample's time, the OTS frame's receive time): seconds in the upper 32
// bits, a binary fraction of a second in the lower 32.
inline constexpr size_t kHeaderBytes = 58;
// A larger body closes the connection that announced it (see TrackingServerOptions).
inline constexpr uint64_t kMaxBodyBytes = uint64_t{1} << 20;

struct MessageHeader {
  int version = 0;
  std::string type;    // "SENSOR", "POINT", "TRANSFORM", "STRING", ...
  std::string device;  // "Imu", "Markers", "Target", ...
  double t_s = 0.0;
  uint64_t body_bytes = 0;
  uint64_t crc = 0;
};

// Reads a header from its 58 bytes. Every bit pattern is a header; DecodeMessage judges it.
MessageHeader ParseHeader(const uint8_t* bytes);

enum class MessageKind {
  kImu,            // SENSOR "Imu"
  kMarkers,        // POINT "Markers"
  kTransform,      // TRANSFORM (any device)
  kString,         // STRING (any device)
  kBadCrc,         // the body's CRC-64 does not match the header's
  kUnknownType,    // a type this service does not take
  kUnknownDevice,  // a known type from another device
  kMalformed,      // a body that does not have the type's layout, or bad values
};

const char* MessageKindName(MessageKind kind);

struct DecodedMessage {
  MessageKind kind = MessageKind::kMalformed;
  MessageHeader header;
  ImuSample imu;                 // kImu; t_s is the header's
  OtsFrame frame;                // kMarkers; t_rx_s is the header's, positions in m
  Pose pose = Pose::Identity();  // kTransform; translation in m
  std::string text;              // kString: the string; otherwise what was wrong
};

// Decodes a message whose header `h` was read and whose body is `body` (h.body_bytes bytes).
// Never throws and never reads outside the body: a bad message is a kind, with the reason.
DecodedMessage DecodeMessage(const MessageHeader& h, const uint8_t* body, size_t body_bytes);

// The messages as bytes, ready to send. t_s must be finite and >= 0 (std::invalid_argument).
std::vector<uint8_t> EncodeImu(const ImuSample& s);
std::vector<uint8_t> EncodeMarkers(const OtsFrame& frame);
std::vector<uint8_t> EncodeTransform(const std::string& device, double t_s, const Pose& W_T_O);
std::vector<uint8_t> EncodeString(const std::string& device, double t_s, const std::string& text);

// Any message from its parts (a CRC-64 computed over `body`), e.g. to build bad ones in tests.
std::vector<uint8_t> EncodeRaw(const std::string& type, const std::string& device, double t_s,
                               const std::vector<uint8_t>& body);

}  // namespace mocomp::net

#endif  // MOCOMP_NET_IGTL_MESSAGES_H_
