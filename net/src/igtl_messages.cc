#include "mocomp/net/igtl_messages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <igtl_header.h>
#include <igtl_point.h>
#include <igtl_sensor.h>
#include <igtl_string.h>
#include <igtl_transform.h>
#include <igtl_util.h>

namespace mocomp::net {
namespace {

constexpr double kTwoTo32 = 4294967296.0;
constexpr int kImuValues = 6;

static_assert(sizeof(igtl_header) == kHeaderBytes, "OpenIGTLink's header is 58 bytes");

// A fixed-size, maybe unterminated text field.
std::string Field(const char* s, size_t n) { return std::string(s, strnlen(s, n)); }

uint64_t PackTime(double t_s) {
  if (!(std::isfinite(t_s) && t_s >= 0.0 && t_s < kTwoTo32)) {
    throw std::invalid_argument("OpenIGTLink time stamps are finite, >= 0 and < 2^32 s, not " +
                                std::to_string(t_s));
  }
  uint64_t sec = static_cast<uint64_t>(t_s);
  double frac = std::round((t_s - static_cast<double>(sec)) * kTwoTo32);
  if (frac >= kTwoTo32) {  // rounded up to the next second
    ++sec;
    frac = 0.0;
  }
  return (sec << 32) | static_cast<uint64_t>(frac);
}

// To the nearest whole nanosecond (the fraction resolves 0.23 ns), as 1e-9 * t_ns: a sample has
// the time it has when read from a session folder's t_ns, bit for bit.
double UnpackTime(uint64_t ts) {
  const uint64_t ns =
      (ts >> 32) * 1000000000u + (((ts & 0xffffffffu) * 1000000000u + (uint64_t{1} << 31)) >> 32);
  return 1e-9 * static_cast<double>(ns);
}

std::vector<uint8_t> Message(const char* type, const std::string& device, double t_s,
                             std::vector<uint8_t> body_network_order) {
  igtl_header h;
  std::memset(&h, 0, sizeof(h));
  h.version = 1;
  // Fixed-size fields, NUL-padded, not terminated when full.
  std::memcpy(h.name, type, std::min(std::strlen(type), sizeof(h.name)));
  std::memcpy(h.device_name, device.data(), std::min(device.size(), sizeof(h.device_name)));
  h.timestamp = PackTime(t_s);
  h.body_size = body_network_order.size();
  h.crc = crc64(body_network_order.data(), body_network_order.size(), 0);
  igtl_header_convert_byte_order(&h);
  std::vector<uint8_t> out(sizeof(h) + body_network_order.size());
  std::memcpy(out.data(), &h, sizeof(h));
  if (!body_network_order.empty()) {
    std::memcpy(out.data() + sizeof(h), body_network_order.data(), body_network_order.size());
  }
  return out;
}

DecodedMessage Bad(DecodedMessage m, MessageKind kind, std::string why) {
  m.kind = kind;
  m.text = std::move(why);
  return m;
}

DecodedMessage DecodeSensor(DecodedMessage m, const uint8_t* body, size_t n) {
  if (n < sizeof(igtl_sensor_header)) return Bad(m, MessageKind::kMalformed, "SENSOR: short body");
  igtl_sensor_header sh;
  std::memcpy(&sh, body, sizeof(sh));
  if (sh.larray != kImuValues || n != sizeof(sh) + kImuValues * sizeof(igtl_float64)) {
    return Bad(m, MessageKind::kMalformed, "SENSOR Imu: 6 float64 values expected");
  }
  igtl_float64 v[kImuValues];
  std::memcpy(v, body + sizeof(sh), sizeof(v));
  igtl_sensor_convert_byte_order(&sh, v);
  for (double x : v) {
    if (!std::isfinite(x))
      return Bad(m, MessageKind::kMalformed, "SENSOR Imu: a value is not finite");
  }
  m.kind = MessageKind::kImu;
  m.imu.t_s = m.header.t_s;
  m.imu.U_w << v[0], v[1], v[2];
  m.imu.U_a << v[3], v[4], v[5];
  return m;
}

DecodedMessage DecodePoints(DecodedMessage m, const uint8_t* body, size_t n) {
  constexpr size_t kElement = sizeof(igtl_point_element);
  if (n % kElement != 0)
    return Bad(m, MessageKind::kMalformed, "POINT: not a whole number of points");
  if (n / kElement > static_cast<size_t>(OtsFrame::kMaxMarkers)) {
    return Bad(m, MessageKind::kMalformed, "POINT Markers: more than 16 markers");
  }
  m.kind = MessageKind::kMarkers;
  m.frame.t_rx_s = m.header.t_s;
  for (size_t k = 0; k < n / kElement; ++k) {
    igtl_point_element e;
    std::memcpy(&e, body + k * kElement, kElement);
    igtl_point_convert_byte_order(&e, 1);
    const std::string name = Field(e.name, IGTL_POINT_LEN_NAME);
    int index = -1;
    if (!name.empty() && name.size() <= 2 &&
        name.find_first_not_of("0123456789") == std::string::npos) {
      index = std::stoi(name);
    }
    if (index < 0 || index >= OtsFrame::kMaxMarkers) {
      return Bad(m, MessageKind::kMalformed,
                 "POINT Markers: a point's name is its marker index "
                 "(\"0\" to \"15\"), not '" +
                     name + "'");
    }
    MarkerObservation obs;
    obs.marker = index;
    obs.W_p = 1e-3 * Eigen::Vector3d(e.position[0], e.position[1], e.position[2]);
    obs.quality = e.radius;
    m.frame.Add(obs);  // the EKF drops non-finite markers and counts them
  }
  return m;
}

DecodedMessage DecodeTransform(DecodedMessage m, const uint8_t* body, size_t n) {
  igtl_float32 t[12];
  if (n != sizeof(t)) return Bad(m, MessageKind::kMalformed, "TRANSFORM: 12 float32 expected");
  std::memcpy(t, body, sizeof(t));
  igtl_transform_convert_byte_order(t);
  m.kind = MessageKind::kTransform;
  // Column-major: the three columns of the rotation, then the translation (mm).
  Eigen::Matrix3d R;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) R(r, c) = t[3 * c + r];
  }
  const Eigen::Vector3d p_mm(t[9], t[10], t[11]);
  if (!R.allFinite() || !p_mm.allFinite() || std::abs(R.determinant() - 1.0) > 1e-3) {
    return Bad(m, MessageKind::kMalformed, "TRANSFORM: not a finite rigid transform");
  }
  // float32 leaves the rotation orthonormal to 1e-7 only: the nearest rotation, exactly one.
  m.pose.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  m.pose.translation() = 1e-3 * p_mm;
  return m;
}

DecodedMessage DecodeString(DecodedMessage m, const uint8_t* body, size_t n) {
  igtl_string_header sh;
  if (n < sizeof(sh)) return Bad(m, MessageKind::kMalformed, "STRING: short body");
  std::memcpy(&sh, body, sizeof(sh));
  igtl_string_convert_byte_order(&sh);
  if (n != sizeof(sh) + sh.length) return Bad(m, MessageKind::kMalformed, "STRING: bad length");
  m.kind = MessageKind::kString;
  m.text.assign(reinterpret_cast<const char*>(body + sizeof(sh)), sh.length);
  return m;
}

}  // namespace

const char* MessageKindName(MessageKind kind) {
  switch (kind) {
    case MessageKind::kImu:
      return "imu";
    case MessageKind::kMarkers:
      return "markers";
    case MessageKind::kTransform:
      return "transform";
    case MessageKind::kString:
      return "string";
    case MessageKind::kBadCrc:
      return "bad CRC";
    case MessageKind::kUnknownType:
      return "unknown type";
    case MessageKind::kUnknownDevice:
      return "unknown device";
    case MessageKind::kMalformed:
      return "malformed";
  }
  return "?";
}

MessageHeader ParseHeader(const uint8_t* bytes) {
  igtl_header h;
  std::memcpy(&h, bytes, sizeof(h));
  igtl_header_convert_byte_order(&h);
  MessageHeader out;
  out.version = h.version;
  out.type = Field(h.name, IGTL_HEADER_TYPE_SIZE);
  out.device = Field(h.device_name, IGTL_HEADER_NAME_SIZE);
  out.t_s = UnpackTime(h.timestamp);
  out.body_bytes = h.body_size;
  out.crc = h.crc;
  return out;
}

DecodedMessage DecodeMessage(const MessageHeader& h, const uint8_t* body, size_t body_bytes) {
  DecodedMessage m;
  m.header = h;
  if (h.version != 1) return Bad(m, MessageKind::kMalformed, "header version 1 expected");
  if (h.body_bytes != body_bytes) return Bad(m, MessageKind::kMalformed, "body size mismatch");
  const bool imu = h.type == "SENSOR", points = h.type == "POINT";
  if (!imu && !points && h.type != "TRANSFORM" && h.type != "STRING") {
    return Bad(m, MessageKind::kUnknownType, "type '" + h.type + "'");
  }
  // const_cast: OpenIGTLink's crc64 takes a non-const pointer and does not write.
  if (crc64(const_cast<uint8_t*>(body), body_bytes, 0) != h.crc) {
    return Bad(m, MessageKind::kBadCrc, h.type + " '" + h.device + "': CRC mismatch");
  }
  if (imu) {
    if (h.device != "Imu") return Bad(m, MessageKind::kUnknownDevice, "SENSOR '" + h.device + "'");
    return DecodeSensor(m, body, body_bytes);
  }
  if (points) {
    if (h.device != "Markers") {
      return Bad(m, MessageKind::kUnknownDevice, "POINT '" + h.device + "'");
    }
    return DecodePoints(m, body, body_bytes);
  }
  if (h.type == "TRANSFORM") return DecodeTransform(m, body, body_bytes);
  return DecodeString(m, body, body_bytes);
}

std::vector<uint8_t> EncodeRaw(const std::string& type, const std::string& device, double t_s,
                               const std::vector<uint8_t>& body) {
  return Message(type.c_str(), device, t_s, body);
}

std::vector<uint8_t> EncodeImu(const ImuSample& s) {
  igtl_sensor_header sh;
  sh.larray = kImuValues;
  sh.status = 0;
  sh.unit = 0;
  igtl_float64 v[kImuValues] = {s.U_w.x(), s.U_w.y(), s.U_w.z(), s.U_a.x(), s.U_a.y(), s.U_a.z()};
  igtl_sensor_convert_byte_order(&sh, v);
  std::vector<uint8_t> body(sizeof(sh) + sizeof(v));
  std::memcpy(body.data(), &sh, sizeof(sh));
  std::memcpy(body.data() + sizeof(sh), v, sizeof(v));
  return Message("SENSOR", "Imu", s.t_s, std::move(body));
}

std::vector<uint8_t> EncodeMarkers(const OtsFrame& frame) {
  std::vector<uint8_t> body(frame.num_markers * sizeof(igtl_point_element));
  for (int k = 0; k < frame.num_markers; ++k) {
    const MarkerObservation& obs = frame.markers[k];
    igtl_point_element e;
    std::memset(&e, 0, sizeof(e));
    std::snprintf(e.name, sizeof(e.name), "%d", obs.marker);
    std::memcpy(e.group_name, "Markers", 7);
    e.rgba[0] = e.rgba[1] = e.rgba[2] = e.rgba[3] = 255;
    for (int i = 0; i < 3; ++i) e.position[i] = static_cast<igtl_float32>(1e3 * obs.W_p[i]);
    e.radius = static_cast<igtl_float32>(obs.quality);
    igtl_point_convert_byte_order(&e, 1);
    std::memcpy(body.data() + k * sizeof(e), &e, sizeof(e));
  }
  return Message("POINT", "Markers", frame.t_rx_s, std::move(body));
}

std::vector<uint8_t> EncodeTransform(const std::string& device, double t_s, const Pose& W_T_O) {
  igtl_float32 t[12];
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) t[3 * c + r] = static_cast<igtl_float32>(W_T_O.linear()(r, c));
  }
  for (int i = 0; i < 3; ++i) t[9 + i] = static_cast<igtl_float32>(1e3 * W_T_O.translation()[i]);
  igtl_transform_convert_byte_order(t);
  std::vector<uint8_t> body(sizeof(t));
  std::memcpy(body.data(), t, sizeof(t));
  return Message("TRANSFORM", device, t_s, std::move(body));
}

std::vector<uint8_t> EncodeString(const std::string& device, double t_s, const std::string& text) {
  igtl_string_header sh;
  sh.encoding = 3;  // US-ASCII (IANA MIBenum)
  sh.length = static_cast<igtl_uint16>(std::min<size_t>(text.size(), 65535));
  const size_t length = sh.length;
  igtl_string_convert_byte_order(&sh);
  std::vector<uint8_t> body(sizeof(sh) + length);
  std::memcpy(body.data(), &sh, sizeof(sh));
  std::memcpy(body.data() + sizeof(sh), text.data(), length);
  return Message("STRING", device, t_s, std::move(body));
}

}  // namespace mocomp::net
