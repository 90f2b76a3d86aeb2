#include "shepherd/job/utf8_fields.h"

#include <cstddef>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "google/protobuf/descriptor.h"
#include "shepherd/common/utf8.h"

namespace shepherd {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

absl::Status Check(const Message& message, const std::string& prefix) {
  const Reflection* reflection = message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const FieldDescriptor* field : fields) {
    const std::string name = prefix + field->name();
    const bool text = field->type() == FieldDescriptor::TYPE_STRING;
    const bool nested = field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    if (!text && !nested) continue;
    const int count = field->is_repeated() ? reflection->FieldSize(message, field) : 1;
    for (int i = 0; i < count; ++i) {
      const std::string path =
          field->is_repeated() ? absl::StrCat(name, "[", i, "]") : name;
      if (text) {
        std::string scratch;
        const std::string& value =
            field->is_repeated()
                ? reflection->GetRepeatedStringReference(message, field, i, &scratch)
                : reflection->GetStringReference(message, field, &scratch);
        const std::size_t bad = FirstInvalidUtf8Byte(value);
        if (bad != value.size()) {
          return absl::InvalidArgumentError(
              absl::StrCat(path, ": not valid UTF-8 (byte ", bad + 1, ")"));
        }
        continue;
      }
      const Message& child = field->is_repeated()
                                 ? reflection->GetRepeatedMessage(message, field, i)
                                 : reflection->GetMessage(message, field);
      if (absl::Status st = Check(child, path + "."); !st.ok()) return st;
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateUtf8Fields(const Message& message) { return Check(message, ""); }

}  // namespace shepherd
