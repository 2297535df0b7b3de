#include "tie/study/study_problems.hpp"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/yaml_reader.hpp"
#include "tie/frontend/input_files.hpp"
#include "tie/planners/problem_preflight.hpp"
#include "tie/planners/problem_validity_checker.hpp"
#include "tie/study/sha256.hpp"
#include "tie/study/study_config.hpp"
#include "tie/study/study_folder.hpp"

namespace tie::study {
namespace fs = std::filesystem;

std::string readProblemText(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() != fs::file_type::not_found && !fs::is_directory(st) && !fs::is_regular_file(st))
    throw InputError(path +
                     ": not a regular file (a study reads a problem file again in every "
                     "trial)");
  return input::readInputFile(path, std::size_t(limits::kProblemFileBytes), "a problem file");
}

std::vector<StudyProblemFile> loadStudyProblems(const std::vector<std::string>& args,
                                                bool uses_library) {
  std::vector<StudyProblemFile> problems;
  std::map<std::string, std::size_t> folders;  // fileSafe(name) -> index
  for (const std::string& arg : args) {
    const std::string file =
        fs::absolute(frontend::resolveProblem(arg, "--problems")).lexically_normal().string();
    const std::string text = readProblemText(file);
    const ProblemFile parsed = parseProblemFile(text, file);
    const Problem& p = parsed.problem;
    checkStudyName(p.name, file + ": name " + nlohmann::json(p.name).dump());
    const auto [it, fresh] = folders.emplace(fileSafe(p.name), problems.size());
    if (!fresh) {
      const StudyProblemFile& other = problems[it->second];
      throw InputError(
          "--problems: " + other.file + " and " + file +
          (other.name == p.name
               ? " both name their problem '" + p.name + "' (a study keeps one folder per problem)"
               : " name their problems '" + other.name + "' and '" + p.name +
                     "', which would share the folder trials/" + it->first));
    }
    // Validity as the planners see it (the workspace too, with FCL), before any trial.
    const ProblemValidityChecker validity(p);
    checkProblemUpFront(
        p, validity,
        uses_library ? std::optional(ReachOptions::fromParams(parsed.config.tie)) : std::nullopt);
    problems.push_back({file, p.name, sha256Hex(text)});
  }
  return problems;
}

}  // namespace tie::study
