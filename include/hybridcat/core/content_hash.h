#pragma once

#include <string>
#include <string_view>

namespace hybridcat {

/// A name for a file's bytes that stays the same wherever the file is copied or renamed and
/// changes when any byte does: "fnv1a-64:" and 16 hex digits of the 64-bit FNV-1a hash. It
/// identifies a picture in the episode log (which photograph an episode saw); it is not a
/// safeguard against someone who crafts a collision on purpose.
std::string contentHash(std::string_view bytes);

}  // namespace hybridcat
