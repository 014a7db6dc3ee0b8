#pragma once
// A guard for corrupt bags: roscpp's deserializer resizes a vector to the length a message
// claims before it reads the elements, so one flipped length byte allocates (and zero-fills) up
// to 32 GB. checkSerializedLengths walks the serialized bytes against the message definition
// (ros::message_traits::definition<M>(), the full text with its nested types) and checks every
// length prefix against the bytes that remain, before anything is deserialized.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace gail_vr {

class SerializedLengthCheck {
public:
  explicit SerializedLengthCheck(const std::string& definition);
  ~SerializedLengthCheck();
  // Empty when every array and string fits in the message's `size` bytes and the fields use
  // them exactly; otherwise what claims too much, e.g. "field observation claims 4294967295
  // float64 values (34359738360 bytes), 24 bytes remain".
  std::string check(const uint8_t* data, size_t size) const;

private:
  struct Types;
  std::unique_ptr<Types> types_;
};

}  // namespace gail_vr
