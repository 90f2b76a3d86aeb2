// Well-formed UTF-8 (RFC 3629): what protobuf's text fields and the hand-written text files
// must hold.
#pragma once

#include <cstddef>
#include <string_view>

namespace shepherd {

// The offset of the first byte that does not begin a well-formed sequence (an overlong form, a
// surrogate, a code point past U+10FFFF, a stray or missing continuation byte), or text.size()
// when there is none.
std::size_t FirstInvalidUtf8Byte(std::string_view text);
bool IsValidUtf8(std::string_view text);

}  // namespace shepherd
