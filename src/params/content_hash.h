// Content hashes that make the parameter table and the optimiser checkpoint tamper-evident: a
// flipped digit or a truncated edit that still parses as JSON is refused instead of used.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace kw {

// 64-bit FNV-1a of the bytes (fast, portable, not cryptographic: detects accidents, not attacks)
std::uint64_t fnv1a_64(const std::string& bytes);
// the hash as 16 lowercase hex digits
std::string hash_hex(std::uint64_t hash);

// The checksum of a JSON document: fnv1a_64 of its compact dump without the "checksum" field.
// nlohmann::json keeps object keys sorted and prints doubles in shortest round-trip form, so a
// document read back from its own dump hashes the same.
std::string json_checksum(const nlohmann::json& document);
// Adds "checksum" to an object.
void add_checksum(nlohmann::json& document);
// Throws InputError naming `source` unless "checksum" is present and matches the content.
void verify_checksum(const nlohmann::json& document, const std::string& source);

}  // namespace kw
