#pragma once
// Text that is safe to put in an error message: a parser's message can quote bytes of the
// input ("last read: '...'"), and a binary file's bytes must not reach the user's terminal.

#include <cstddef>
#include <string>
#include <string_view>

namespace packbot::geometry {

/// `text` with every byte outside printable ASCII (and the backslash) written as \xNN, cut
/// after `max_bytes` input bytes with "..." appended.
std::string PrintableText(std::string_view text, std::size_t max_bytes = 300);

}  // namespace packbot::geometry
