#include "verify/sha256.hpp"

#include <openssl/evp.h>

#include <stdexcept>

namespace dpcheck::verify {

std::string sha256_hex(std::string_view data) {
  // OpenSSL's libcrypto (Debian's libssl-dev): a hash is what a well-kept library is for.
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data.data(), data.size(), digest, &length, EVP_sha256(), nullptr) != 1 ||
      length != 32)
    throw std::runtime_error("SHA-256: OpenSSL's EVP_Digest failed");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += kHex[digest[i] >> 4];
    out += kHex[digest[i] & 0xF];
  }
  return out;
}

}  // namespace dpcheck::verify
