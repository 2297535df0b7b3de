// `tie` on a file system that fills up while it writes (a small tmpfs of its own): stdout cut in
// the middle of a document is exit 2 with one line, a file output fails without leaving a partial
// file or a temporary beside it, and a study that runs out of room loses no record and doubles
// none: its results.csv stays equal to its records, and the same command finishes it once there is
// room. Unlike /dev/full (test_cli_outputs.cpp), the first writes here succeed.
//
// Mounting a tmpfs needs root (CAP_SYS_ADMIN), as CI runs; elsewhere the tests are skipped with
// the reason.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_files.hpp"
#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using tie_test::problemPath;
using tie_test::readFile;
using tie_test::startTie;
using tie_test::waitFor;
using tie_test::withoutProgress;

constexpr std::size_t kPage = 4096;  // tmpfs hands out whole pages

fs::path tempFolder(const std::string& name) {
  return tie_test::freshFolder("cli_full_disk", name);
}

// A tmpfs of `bytes` mounted at a fresh folder for the test's lifetime; `leaveRoom` fills it with
// a ballast file so that only `room` bytes stay free.
class SmallFileSystem {
 public:
  explicit SmallFileSystem(std::size_t bytes) : root_(tempFolder("mount")) {
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0700";
    if (::mount("tmpfs", root_.c_str(), "tmpfs", 0, options.c_str()) == 0)
      mounted_ = true;
    else
      reason_ = std::strerror(errno);
  }
  ~SmallFileSystem() {
    if (mounted_) ::umount2(root_.c_str(), MNT_DETACH);
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  SmallFileSystem(const SmallFileSystem&) = delete;
  SmallFileSystem& operator=(const SmallFileSystem&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& reason() const { return reason_; }
  const fs::path& root() const { return root_; }
  fs::path ballast() const { return root_ / "ballast"; }

  // Fills the file system up to its last `room` bytes (whole pages).
  void leaveRoom(std::size_t room) {
    fs::remove(ballast());
    std::ofstream out(ballast(), std::ios::binary);
    const std::string page(kPage, 'b');
    while (out.write(page.data(), page.size()) && out.flush()) {
    }
    out.close();
    const std::size_t full = fs::file_size(ballast()) / kPage * kPage;
    fs::resize_file(ballast(), full > room ? full - room : 0);
  }
  void makeRoom() { fs::remove(ballast()); }

  // Every entry but the ballast, as paths relative to the root.
  std::vector<std::string> entries() const {
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(root_))
      if (e.path() != ballast()) found.push_back(fs::relative(e.path(), root_).string());
    return found;
  }

 private:
  fs::path root_;
  bool mounted_ = false;
  std::string reason_;
};

#define TIE_NEED_MOUNT(fsys)                                                                  \
  if (!(fsys).mounted())                                                                      \
  GTEST_SKIP() << "cannot mount a tmpfs (" << (fsys).reason() << "): these tests need root, " \
               << "as CI runs them"

struct Exit {
  int status;
  std::string err;
};

Exit runWithStdout(const std::vector<std::string>& args, const fs::path& out) {
  const fs::path err = tempFolder("err") / "stderr";
  const int status = waitFor(startTie(args, out.string(), err.string()));
  return {status, readFile(err)};
}

TEST(CliFullDisk, StdoutCutInTheMiddleOfADocumentIsExitTwo) {
  SmallFileSystem small(1 << 20);
  TIE_NEED_MOUNT(small);
  const std::string toy = problemPath("toy2d");
  const fs::path scratch = tempFolder("scratch");
  {
    std::ofstream points(scratch / "points.csv");
    for (int i = 0; i < 20000; ++i) points << (i % 2 ? "1,0.1,0.2\n" : "0.5,0,0\n");
  }
  const std::vector<std::vector<std::string>> commands = {
      {"reach", toy},
      {"sample", toy, "--cost", "6", "--count", "4000"},
      {"inside", toy, "--cost", "6", "--points", (scratch / "points.csv").string()},
      {"plan", toy, "--strategy", "uniform", "--iterations", "20000", "--seed", "2"},
  };
  for (const auto& args : commands) {
    std::string command;
    for (const std::string& a : args) command += " " + a;
    // The whole output on a disk with room, then half of it on the small one.
    const Exit whole = runWithStdout(args, scratch / "stdout");
    ASSERT_EQ(whole.status, 0) << command << "\n" << whole.err;
    const std::size_t size = fs::file_size(scratch / "stdout");
    ASSERT_GE(size, 4 * kPage) << command << ": the test needs an output of several pages";
    small.leaveRoom(size / 2 / kPage * kPage);
    const fs::path cut = small.root() / "stdout";
    const Exit r = runWithStdout(args, cut);
    EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
    EXPECT_EQ(withoutProgress(r.err),
              "tie: error: stdout: cannot write (No space left on device)\n")
        << command;
    EXPECT_GT(fs::file_size(cut), 0u) << command << ": the first writes succeed";
    EXPECT_LT(fs::file_size(cut), size) << command;
    fs::remove(cut);
  }
}

TEST(CliFullDisk, ASavedTreeThatDoesNotFitLeavesNoFile) {
  SmallFileSystem small(1 << 20);
  TIE_NEED_MOUNT(small);
  const fs::path scratch = tempFolder("tree");
  const std::vector<std::string> plan = {
      "plan", problemPath("toy2d"), "--strategy", "uniform", "--iterations", "20000", "--seed",
      "2"};
  std::vector<std::string> args = plan;
  args.insert(args.end(), {"--save-tree", (scratch / "t.json").string()});
  ASSERT_EQ(runWithStdout(args, scratch / "stdout").status, 0);
  const std::size_t size = fs::file_size(scratch / "t.json");
  ASSERT_GE(size, 4 * kPage);

  small.leaveRoom(size / 2 / kPage * kPage);
  const std::string tree = (small.root() / "t.json").string();
  args = plan;
  args.insert(args.end(), {"--save-tree", tree});
  const Exit r = runWithStdout(args, scratch / "stdout");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(withoutProgress(r.err), "tie: error: --save-tree: " + tree +
                                        ": cannot write (No space left on device) (the plan is "
                                        "on stdout)\n");
  EXPECT_EQ(json::parse(readFile(scratch / "stdout"))["problem"], "toy2d");
  EXPECT_EQ(small.entries(), std::vector<std::string>{}) << "no partial file, no temporary";
}

// The rows of a results.csv, sorted: the file is appended in the order the trials finish.
std::vector<std::string> sortedRows(const std::string& csv) {
  std::istringstream in(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  std::sort(rows.begin(), rows.end());
  return rows;
}

// results.csv's rows as `tie study --collect` rederives them from the records.
std::vector<std::string> collected(const fs::path& study) {
  const fs::path copy = tempFolder("collect") / "study";
  fs::copy(study, copy, fs::copy_options::recursive);
  const Exit r =
      runWithStdout({"study", "--out", copy.string(), "--collect"}, copy.parent_path() / "stdout");
  EXPECT_EQ(r.status, 0) << r.err;
  return sortedRows(readFile(copy / "results.csv"));
}

TEST(CliFullDisk, AStudyThatRunsOutOfRoomLosesNothingAndResumes) {
  SmallFileSystem small(1 << 20);
  TIE_NEED_MOUNT(small);
  const fs::path study = small.root() / "study";
  const std::vector<std::string> args = {"study",       "--problems", "toy2d",       "--strategies",
                                         "uniform,tie", "--trials",   "6",           "--iterations",
                                         "3000",        "--out",      study.string()};
  const fs::path scratch = tempFolder("study");
  // Room for the folder's set-up and a few trials, not for twelve.
  small.leaveRoom(12 * kPage);
  const Exit full = runWithStdout(args, scratch / "stdout");
  EXPECT_EQ(full.status, 2) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  Exit verify = runWithStdout({"study", "--verify", study.string()}, scratch / "verify");
  ASSERT_EQ(verify.status, 0) << verify.err;
  const json partial = json::parse(readFile(scratch / "verify"));
  EXPECT_TRUE(partial["consistent"].get<bool>());
  EXPECT_LT(partial["records"].get<int>(), 12);
  small.makeRoom();
  EXPECT_EQ(sortedRows(readFile(study / "results.csv")), collected(study))
      << "results.csv = its records";

  const Exit resumed = runWithStdout(args, scratch / "stdout");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  verify = runWithStdout({"study", "--verify", study.string()}, scratch / "verify");
  ASSERT_EQ(verify.status, 0) << verify.err;
  const json done = json::parse(readFile(scratch / "verify"));
  EXPECT_TRUE(done["consistent"].get<bool>());
  EXPECT_EQ(done["records"], 12);
  EXPECT_EQ(done["planners"], (json{{"tie", 6}, {"uniform", 6}}));
  EXPECT_EQ(sortedRows(readFile(study / "results.csv")), collected(study));
  for (const std::string& entry : small.entries())
    EXPECT_EQ(entry.find(".tmp"), std::string::npos) << entry << ": a temporary left behind";
}

}  // namespace
