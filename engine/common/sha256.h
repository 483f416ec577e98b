#pragma once

// SHA-256 digests (FIPS 180-4), for recording exactly which file a result
// came from — a trained model names the labels file it learned from by its
// digest, so a later edit of that file is detectable. OpenSSL's EVP
// interface computes them; it stays private to engine/common.

#include <filesystem>
#include <string>
#include <string_view>

namespace intentscope {

/// The SHA-256 of `bytes` as 64 lower-case hex digits, e.g. "" →
/// "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855".
std::string Sha256Hex(std::string_view bytes);

/// The SHA-256 of the file's contents (read in chunks, any size), as
/// Sha256Hex. Throws std::runtime_error naming the file when it cannot be
/// opened or read.
std::string Sha256OfFile(const std::filesystem::path& file);

}  // namespace intentscope
