// libFuzzer target: the readers of a study folder's own files on arbitrary bytes, each input
// through all of them: a trial record (trials/.../trial-<k>.json), the study header
// (study.json), a task of the Slurm task list and a planner configuration. A malformed document
// must end in the JSON parser's exception or in the readers' std::runtime_error naming the
// field (tie study turns both into exit 2); any other exception, a crash or a sanitizer report is
// a finding. What a reader accepts must also survive writing and reading back unchanged (the
// study writes these files with toJson and reads them with the same readers).
//
// The text is read as the study reads its files (parseDocument: nlohmann's parser with the
// study's depth limit). The parser reports a number beyond double's range ("1e400") as
// json::out_of_range (406), not as a parse_error; the study's callers catch both
// (std::exception) and name the file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "tie/study/json_fields.hpp"
#include "tie/study/study_config.hpp"
#include "tie/study/study_header.hpp"
#include "tie/study/trial_record.hpp"

namespace {

namespace study = tie::study;
using nlohmann::json;

// Reads `j` with `read`; if it is accepted, writes it with toJson, reads that back and checks
// that it writes the same again.
template <class Read>
void roundTrip(const json& j, const Read& read) {
  decltype(read(j)) value;
  try {
    value = read(j);
  } catch (const std::runtime_error&) {
    return;
  }
  const std::string written = study::toJson(value).dump();
  const std::string again = study::toJson(read(json::parse(written))).dump();
  if (again != written) std::abort();  // the reader does not read back what the study writes
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  json j;
  try {
    j = study::parseDocument(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const json::exception&) {
    return 0;
  } catch (const std::runtime_error&) {  // nested deeper than kMaxJsonDepth
    return 0;
  }
  roundTrip(j, [](const json& d) { return study::recordFromJson(d); });
  roundTrip(j, [](const json& d) { return study::headerFromJson(d); });
  roundTrip(j, [](const json& d) { return study::trialSpecFromJson(d); });
  roundTrip(j, [](const json& d) { return study::plannerConfigFromJson(d); });
  return 0;
}
