#include "params/content_hash.h"

#include <cstdio>

#include "core/error.h"

namespace kw {

std::uint64_t fnv1a_64(const std::string& bytes) {
  // FNV-1a, 64-bit offset basis and prime
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hash_hex(std::uint64_t hash) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

std::string json_checksum(const nlohmann::json& document) {
  nlohmann::json copy = document;
  if (copy.is_object()) copy.erase("checksum");
  return hash_hex(fnv1a_64(copy.dump()));
}

void add_checksum(nlohmann::json& document) {
  document["checksum"] = json_checksum(document);
}

void verify_checksum(const nlohmann::json& document, const std::string& source) {
  if (!document.is_object() || !document.contains("checksum") || !document["checksum"].is_string())
    throw InputError(source, 0, "field \"checksum\" is missing");
  const std::string expected = json_checksum(document);
  if (document["checksum"].get<std::string>() != expected)
    throw InputError(source, 0,
                     "checksum mismatch (the file is corrupted or was edited by hand): stored " +
                         document["checksum"].get<std::string>() + ", content hashes to " +
                         expected);
}

}  // namespace kw
