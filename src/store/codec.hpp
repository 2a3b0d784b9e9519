#pragma once
// How heed values are written into the database (internal to heed_store): predicates and
// constraints as JSON naming parts by id (readable with the sqlite3 shell, independent of
// part indices), tables as little-endian blobs, hyperparameters as JSON.
// nlohmann/json is included by codec.cpp alone (and the tests): database.cpp, which only
// writes the text, compiles without it (docs/design.md, "Where the time goes").
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/diagnostic.hpp"
#include "heed/learn/hyperparameters.hpp"
#include "heed/learn/progress.hpp"

namespace heed::store::codec {

/// `free`: an advice's free pairs ("either way"), written after its predicates as
/// {"kind": "free", "a": ID, "b": ID}.
nlohmann::json predicates_json(const Assembly& a, const std::vector<Predicate>& ps,
                               const std::vector<std::pair<PartIndex, PartIndex>>& free = {});
nlohmann::json constraints_json(const Assembly& a, const std::vector<Constraint>& cs);
nlohmann::json hyper_json(const learn::Hyperparameters& h);
/// The trainer's progress; the window is a string of 0 and 1, oldest first.
nlohmann::json progress_json(const learn::TrainingProgress& p);
/// The same, as the text a column holds (`dump()` of the above).
std::string predicates_text(const Assembly& a, const std::vector<Predicate>& ps,
                            const std::vector<std::pair<PartIndex, PartIndex>>& free = {});
std::string constraints_text(const Assembly& a, const std::vector<Constraint>& cs);
std::string hyper_text(const learn::Hyperparameters& h);
std::string progress_text(const learn::TrainingProgress& p);

/// The inverses; the error message says what is wrong (the caller adds the file and row).
/// parse_predicates() puts the free pairs in `free` when it is given (else they are refused).
Expected<std::vector<Predicate>> parse_predicates(const Assembly& a, const std::string& text,
                                                  std::vector<std::pair<PartIndex, PartIndex>>* free = nullptr);
Expected<std::vector<Constraint>> parse_constraints(const Assembly& a, const std::string& text);
Expected<learn::Hyperparameters> parse_hyper(const std::string& text);
Expected<learn::TrainingProgress> parse_progress(const std::string& text);

std::string encode(const std::vector<std::uint64_t>& v);
std::string encode(const std::vector<std::uint32_t>& v);
std::string encode(const std::vector<std::uint16_t>& v);
std::string encode(const std::vector<double>& v);
bool decode(const std::string& bytes, std::vector<std::uint64_t>& out);
bool decode(const std::string& bytes, std::vector<std::uint32_t>& out);
bool decode(const std::string& bytes, std::vector<std::uint16_t>& out);
bool decode(const std::string& bytes, std::vector<double>& out);

/// FNV-1a 64.
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL);
std::string hex64(std::uint64_t v);

}  // namespace heed::store::codec
