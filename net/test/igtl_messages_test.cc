#include "mocomp/net/igtl_messages.h"

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp::net {
namespace {

DecodedMessage RoundTrip(const std::vector<uint8_t>& bytes) {
  EXPECT_GE(bytes.size(), kHeaderBytes);
  const MessageHeader h = ParseHeader(bytes.data());
  return DecodeMessage(h, bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes);
}

TEST(IgtlMessages, ImuSampleRoundTripsWithItsTimeStamp) {
  ImuSample s;
  s.t_s = 12.345678912;
  s.U_w << 0.1, -0.2, 0.3;
  s.U_a << 0.4, 9.81, -1.5;
  const DecodedMessage m = RoundTrip(EncodeImu(s));
  ASSERT_EQ(m.kind, MessageKind::kImu) << m.text;
  EXPECT_EQ(m.header.type, "SENSOR");
  EXPECT_EQ(m.header.device, "Imu");
  EXPECT_NEAR(m.imu.t_s, s.t_s, 1e-9);  // a 2^-32 s fraction
  EXPECT_EQ(m.imu.U_w, s.U_w);          // float64 on the wire
  EXPECT_EQ(m.imu.U_a, s.U_a);
}

TEST(IgtlMessages, MarkersCarryIndexPositionInMillimetresAndQuality) {
  OtsFrame f;
  f.t_rx_s = 3.5;
  f.Add({2, {0.1, -0.2, 1.9}, 0.8});
  f.Add({15, {0.0, 0.0, 2.0}, 1.0});
  const DecodedMessage m = RoundTrip(EncodeMarkers(f));
  ASSERT_EQ(m.kind, MessageKind::kMarkers) << m.text;
  ASSERT_EQ(m.frame.num_markers, 2);
  EXPECT_EQ(m.frame.markers[1].marker, 15);
  // float32 millimetres: 2 m to about 1e-4 mm.
  EXPECT_LT((m.frame.markers[0].W_p - f.markers[0].W_p).norm(), 1e-7);
  EXPECT_FLOAT_EQ(static_cast<float>(m.frame.markers[0].quality), 0.8f);
  EXPECT_DOUBLE_EQ(m.frame.t_rx_s, 3.5);
}

TEST(IgtlMessages, TransformAndStringRoundTrip) {
  const Pose T = MakePose({0.1, 0.2, 1.8}, {0.3, -0.2, 0.1});
  const DecodedMessage t = RoundTrip(EncodeTransform("Target", 1.0, T));
  ASSERT_EQ(t.kind, MessageKind::kTransform);
  EXPECT_TRUE(testing::IsNearPose(t.pose, T, 1e-7, 1e-6));
  const DecodedMessage s = RoundTrip(EncodeString("Status", 1.0, "tracking"));
  ASSERT_EQ(s.kind, MessageKind::kString);
  EXPECT_EQ(s.text, "tracking");
}

TEST(IgtlMessages, BadMessagesAreKindsWithAReasonNeverReads) {
  ImuSample s;
  std::vector<uint8_t> bytes = EncodeImu(s);
  bytes.back() ^= 0x01;  // one bit of the body
  EXPECT_EQ(RoundTrip(bytes).kind, MessageKind::kBadCrc);
  EXPECT_EQ(RoundTrip(EncodeRaw("IMAGE", "Imu", 0.0, {1, 2, 3})).kind, MessageKind::kUnknownType);
  std::vector<uint8_t> body(10 + 6 * 8, 0);
  body[0] = 6;
  EXPECT_EQ(RoundTrip(EncodeRaw("SENSOR", "Gyro", 0.0, body)).kind, MessageKind::kUnknownDevice);
  body[0] = 200;  // announces 200 values that the body does not hold
  const DecodedMessage m = RoundTrip(EncodeRaw("SENSOR", "Imu", 0.0, body));
  EXPECT_EQ(m.kind, MessageKind::kMalformed);
  EXPECT_NE(m.text.find("6 float64"), std::string::npos) << m.text;
  EXPECT_EQ(RoundTrip(EncodeRaw("POINT", "Markers", 0.0, std::vector<uint8_t>(135))).kind,
            MessageKind::kMalformed);
  // A header whose body size disagrees with the bytes handed over.
  const std::vector<uint8_t> good = EncodeString("Status", 0.0, "x");
  const MessageHeader h = ParseHeader(good.data());
  EXPECT_EQ(DecodeMessage(h, good.data() + kHeaderBytes, 1).kind, MessageKind::kMalformed);
}

TEST(IgtlMessages, MarkerNamesMustBeIndices) {
  OtsFrame f;
  f.Add({1, {0, 0, 1}, 1.0});
  std::vector<uint8_t> bytes = EncodeMarkers(f);
  // The first point's name field starts the body: make it "x" and fix the CRC by re-encoding.
  std::vector<uint8_t> body(bytes.begin() + kHeaderBytes, bytes.end());
  body[0] = 'x';
  const DecodedMessage m = RoundTrip(EncodeRaw("POINT", "Markers", 0.0, body));
  EXPECT_EQ(m.kind, MessageKind::kMalformed);
  EXPECT_NE(m.text.find("marker index"), std::string::npos) << m.text;
}

}  // namespace
}  // namespace mocomp::net
