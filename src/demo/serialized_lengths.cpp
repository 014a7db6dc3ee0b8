#include "gail_vr/demo/serialized_lengths.h"

#include <cstring>
#include <map>
#include <sstream>
#include <vector>

namespace gail_vr {

namespace {

struct Field {
  std::string type, name;
  long count = 1;  // -1: variable length (a uint32 prefix), else the fixed count; 1 for a scalar
};

using TypeMap = std::map<std::string, std::vector<Field>>;

// Bytes of a primitive, 0 for string (length-prefixed), -1 for a message type.
long primitiveSize(const std::string& t) {
  static const std::map<std::string, long> sizes{{"bool", 1},    {"int8", 1},  {"uint8", 1},    {"byte", 1},
                                                 {"char", 1},    {"int16", 2}, {"uint16", 2},   {"int32", 4},
                                                 {"uint32", 4},  {"int64", 8}, {"uint64", 8},   {"float32", 4},
                                                 {"float64", 8}, {"time", 8},  {"duration", 8}, {"string", 0}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? -1 : it->second;
}

std::vector<Field> parseFields(const std::string& block) {
  std::vector<Field> fields;
  std::istringstream in(block);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    Field f;
    if (!(words >> f.type >> f.name) || f.name.find('=') != std::string::npos || line.find('=') != std::string::npos)
      continue;  // blank, comment or constant
    const size_t bracket = f.type.find('[');
    if (bracket != std::string::npos) {
      const std::string n = f.type.substr(bracket + 1, f.type.find(']') - bracket - 1);
      f.count = n.empty() ? -1 : std::stol(n);
      f.type = f.type.substr(0, bracket);
    }
    fields.push_back(f);
  }
  return fields;
}

// The top-level type is "", nested ones by their full name ("MSG: pkg/Type" blocks).
TypeMap parseDefinition(const std::string& definition) {
  TypeMap types;
  const std::string separator(80, '=');
  std::string name, block;
  std::istringstream in(definition);
  std::string line;
  auto flush = [&] { types[name] = parseFields(block); };
  while (std::getline(in, line)) {
    if (line == separator) {
      flush();
      block.clear();
      if (std::getline(in, line) && line.compare(0, 5, "MSG: ") == 0) name = line.substr(5);
      continue;
    }
    block += line + '\n';
  }
  flush();
  return types;
}

class Walker {
public:
  Walker(const TypeMap& types, const uint8_t* data, size_t size) : types_(types), data_(data), size_(size) {}

  bool walk(const std::string& type, const std::string& context) {
    const std::vector<Field>* fields = resolve(type, context);
    if (!fields) return false;
    for (const Field& f : *fields) {
      uint64_t count = uint64_t(f.count);
      if (f.count < 0 && !readLength(f.name, count)) return false;
      const long elem = primitiveSize(f.type);
      if (elem > 0) {
        if (!take(f.name, count, uint64_t(elem), f.type)) return false;
      } else if (elem == 0) {  // strings
        for (uint64_t k = 0; k < count; ++k) {
          uint64_t len;
          if (!readLength(f.name, len) || !take(f.name, len, 1, "string")) return false;
        }
      } else {
        if (count > size_ - pos_ + 1)
          return fail(f.name, "claims " + std::to_string(count) + " " + f.type + " elements");
        const std::string nested = qualified(f.type, type);
        for (uint64_t k = 0; k < count; ++k)
          if (!walk(nested, f.name)) return false;
      }
    }
    return true;
  }

  bool finished() {
    if (pos_ == size_) return true;
    return fail("message", std::to_string(size_ - pos_) + " bytes after the last field");
  }
  const std::string& problem() const { return problem_; }

private:
  // "Header" is std_msgs/Header; a name without a package is looked up in the enclosing type's.
  std::string qualified(const std::string& t, const std::string& enclosing) const {
    if (t == "Header") return "std_msgs/Header";
    if (t.find('/') != std::string::npos) return t;
    const size_t slash = enclosing.find('/');
    if (slash != std::string::npos) return enclosing.substr(0, slash + 1) + t;
    for (const auto& kv : types_)  // the top-level type's package is not in its block: any match
      if (kv.first.size() > t.size() && kv.first.compare(kv.first.size() - t.size() - 1, t.size() + 1, "/" + t) == 0)
        return kv.first;
    return t;
  }
  const std::vector<Field>* resolve(const std::string& type, const std::string& context) {
    const auto it = types_.find(type);
    if (it != types_.end()) return &it->second;
    fail(context, "type " + type + " is not in the message definition");
    return nullptr;
  }
  bool readLength(const std::string& field, uint64_t& len) {
    if (size_ - pos_ < 4) return fail(field, "length prefix past the end of the message");
    uint32_t v;
    std::memcpy(&v, data_ + pos_, 4);
    pos_ += 4;
    len = v;
    return true;
  }
  bool take(const std::string& field, uint64_t count, uint64_t elem, const std::string& type) {
    const uint64_t left = size_ - pos_;
    if (count > left / elem)
      return fail(field, "claims " + std::to_string(count) + " " + type + " values (" + std::to_string(count * elem) +
                             " bytes), " + std::to_string(left) + " bytes remain");
    pos_ += count * elem;
    return true;
  }
  bool fail(const std::string& field, const std::string& what) {
    problem_ = "field " + field + " " + what;
    return false;
  }

  const TypeMap& types_;
  const uint8_t* data_;
  size_t size_, pos_ = 0;
  std::string problem_;
};

}  // namespace

struct SerializedLengthCheck::Types {
  TypeMap map;
};

SerializedLengthCheck::SerializedLengthCheck(const std::string& definition)
    : types_(new Types{parseDefinition(definition)}) {}

SerializedLengthCheck::~SerializedLengthCheck() = default;

std::string SerializedLengthCheck::check(const uint8_t* data, size_t size) const {
  Walker w(types_->map, data, size);
  if (w.walk("", "message") && w.finished()) return {};
  return w.problem();
}

}  // namespace gail_vr
