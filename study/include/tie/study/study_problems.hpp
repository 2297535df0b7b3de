#pragma once
// The problems of a study, checked before the study writes anything: read as every problem file
// is (the engine's reader, up to limits::kProblemFileBytes) and from regular files only (every
// trial reads its file again and checks its SHA-256, which a FIFO or a device could not give
// twice); names usable as the study's folder and file names and distinct (also after fileSafe);
// and each checked against its own obstacles (problem_preflight.hpp: a start or a goal no plan can
// use is refused, exit 2, before any trial runs).
#include <string>
#include <vector>

namespace tie::study {

struct StudyProblemFile {
  std::string file, name, sha256;
};

// The bytes of a problem file; InputError "<path>: ..." when it is not a regular file (links to
// one are followed: problem files are the user's, not the study's), cannot be read or is larger
// than limits::kProblemFileBytes.
std::string readProblemText(const std::string& path);

// Every problem of --problems (paths or shipped names), loaded and checked; `uses_library`: some
// planner of the study builds the reachability library (then the goal-inflation warning of the
// preflight applies).
std::vector<StudyProblemFile> loadStudyProblems(const std::vector<std::string>& args,
                                                bool uses_library);

}  // namespace tie::study
