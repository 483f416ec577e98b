#pragma once

// XXH64 (Yann Collet's xxHash, 64-bit variant, specification
// https://github.com/Cyan4973/xxHash/blob/dev/doc/xxhash_spec.md): a fast,
// non-cryptographic 64-bit hash (about 20 GB/s here; SHA-256 ten times
// slower even with the CPU's SHA extensions). A study's manifest
// records it for every stream file, so that a file edited by hand or taken
// from another save of the study is reported by name on load
// (docs/FORMAT.md, "Manifest"); SHA-256 (sha256.h) stays for provenance,
// where a digest must identify a file beyond accident.

#include <cstdint>
#include <string>
#include <string_view>

namespace intentscope {

/// XXH64 of `bytes` with `seed`, as the reference implementation's
/// XXH64(data, len, seed); e.g. "" → 0xef46db3751d8e999.
std::uint64_t XxHash64(std::string_view bytes, std::uint64_t seed = 0);

/// XxHash64 as 16 lower-case hex digits, the way `xxhsum -H1` prints it.
std::string XxHash64Hex(std::string_view bytes);

}  // namespace intentscope
