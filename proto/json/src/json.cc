#include "shepherd/json/json.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "absl/strings/escaping.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/message.h"

namespace shepherd::json {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

// One value of `field` (element `index` when repeated, else -1).
std::string Value(const Message& m, const FieldDescriptor* field, int index) {
  const Reflection* r = m.GetReflection();
  const bool rep = index >= 0;
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      return Number(static_cast<std::int64_t>(rep ? r->GetRepeatedInt32(m, field, index) : r->GetInt32(m, field)));
    case FieldDescriptor::CPPTYPE_INT64:
      return Number(static_cast<std::int64_t>(rep ? r->GetRepeatedInt64(m, field, index) : r->GetInt64(m, field)));
    case FieldDescriptor::CPPTYPE_UINT32:
      return Number(static_cast<std::uint64_t>(rep ? r->GetRepeatedUInt32(m, field, index) : r->GetUInt32(m, field)));
    case FieldDescriptor::CPPTYPE_UINT64:
      return Number(static_cast<std::uint64_t>(rep ? r->GetRepeatedUInt64(m, field, index) : r->GetUInt64(m, field)));
    case FieldDescriptor::CPPTYPE_DOUBLE:
      return Number(rep ? r->GetRepeatedDouble(m, field, index) : r->GetDouble(m, field));
    case FieldDescriptor::CPPTYPE_FLOAT:
      return Number(static_cast<double>(rep ? r->GetRepeatedFloat(m, field, index) : r->GetFloat(m, field)));
    case FieldDescriptor::CPPTYPE_BOOL:
      return (rep ? r->GetRepeatedBool(m, field, index) : r->GetBool(m, field)) ? "true" : "false";
    case FieldDescriptor::CPPTYPE_ENUM: {
      const int v = rep ? r->GetRepeatedEnumValue(m, field, index) : r->GetEnumValue(m, field);
      const auto* e = field->enum_type()->FindValueByNumber(v);
      return e != nullptr ? String(e->name()) : Number(static_cast<std::int64_t>(v));
    }
    case FieldDescriptor::CPPTYPE_STRING: {
      const std::string s = rep ? r->GetRepeatedString(m, field, index) : r->GetString(m, field);
      return field->type() == FieldDescriptor::TYPE_BYTES ? String(absl::Base64Escape(s)) : String(s);
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      return FromMessage(rep ? r->GetRepeatedMessage(m, field, index) : r->GetMessage(m, field));
  }
  return "null";
}

}  // namespace

std::string String(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += static_cast<char>(c);
    }
  }
  out += '"';
  return out;
}

std::string Number(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : "null";
}

std::string Number(std::int64_t x) { return std::to_string(x); }
std::string Number(std::uint64_t x) { return std::to_string(x); }

std::string FromMessage(const Message& message) {
  const auto* d = message.GetDescriptor();
  const Reflection* r = message.GetReflection();
  std::string out = "{";
  bool first = true;
  for (int i = 0; i < d->field_count(); ++i) {
    const FieldDescriptor* field = d->field(i);
    if (!field->is_repeated() && field->has_presence() && !r->HasField(message, field)) continue;
    out += first ? "" : ",";
    first = false;
    out += String(field->name());
    out += ':';
    if (field->is_map()) {
      // A map is a repeated message of key and value: an object keyed by the key's text.
      out += '{';
      for (int k = 0; k < r->FieldSize(message, field); ++k) {
        const Message& entry = r->GetRepeatedMessage(message, field, k);
        const auto* key = entry.GetDescriptor()->field(0);
        std::string key_text = Value(entry, key, -1);
        if (key_text.front() != '"') key_text = String(key_text);
        out += (k > 0 ? "," : "") + key_text + ":" + Value(entry, entry.GetDescriptor()->field(1), -1);
      }
      out += '}';
    } else if (field->is_repeated()) {
      out += '[';
      for (int k = 0; k < r->FieldSize(message, field); ++k) {
        out += (k > 0 ? "," : "") + Value(message, field, k);
      }
      out += ']';
    } else {
      out += Value(message, field, -1);
    }
  }
  out += '}';
  return out;
}

}  // namespace shepherd::json
