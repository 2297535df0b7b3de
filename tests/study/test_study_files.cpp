// The readers of a study folder's own JSON files (study/include/tie/study/json_fields.hpp,
// trial_record.hpp) on inputs found while fuzzing them (fuzz/study_files_fuzzer.cpp), kept under
// tests/data/fuzz/study_files/: each is refused with its message instead of crashing.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tie/study/json_fields.hpp"
#include "tie/study/trial_record.hpp"

namespace {

namespace study = tie::study;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A trial record whose planner_config nests 100 000 arrays: nlohmann's parser reads it
// (iteratively), but converting it to the record's ordered_json recursed once per level and
// overflowed the stack (AddressSanitizer: stack-overflow in recordFromJson). The study's
// files are now read with a depth limit.
TEST(StudyFiles, DeeplyNestedRecordIsRefused) {
  const std::string text = readText(std::string(TIE_SOURCE_DIR) +
                                    "/tests/data/fuzz/study_files/record_deep_planner_config.json");
  ASSERT_GT(text.size(), 200000u);
  try {
    study::parseDocument(text);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "nested deeper than 32 levels");
  }
}

// The limit is far above what the study writes: a real record (from a small study, the fuzzer's
// seed) reads as before.
TEST(StudyFiles, RealRecordIsWithinTheDepthLimit) {
  const study::TrialRecord r = study::recordFromJson(study::parseDocument(readText(
      std::string(TIE_SOURCE_DIR) + "/fuzz/corpus/study_files_fuzzer/record_tie_n_s3.json")));
  EXPECT_EQ(r.label, "tie n_s=3");
  EXPECT_EQ(r.trial, 1);
}

// Exactly kMaxJsonDepth arrays inside each other are allowed, one more is not.
TEST(StudyFiles, DepthLimitIsExact) {
  const auto nested = [](int levels) {
    return std::string(std::size_t(levels), '[') + std::string(std::size_t(levels), ']');
  };
  EXPECT_NO_THROW(study::parseDocument(nested(study::kMaxJsonDepth)));
  EXPECT_NO_THROW(study::parseDocument("[" + nested(study::kMaxJsonDepth - 1) + ", 1, {}]"));
  EXPECT_THROW(study::parseDocument(nested(study::kMaxJsonDepth + 1)), std::runtime_error);
  EXPECT_THROW(study::parseDocument("{\"a\": " + nested(study::kMaxJsonDepth) + "}"),
               std::runtime_error);
}

}  // namespace
