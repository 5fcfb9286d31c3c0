// reliability_check_outputs: reads back every file the tools left under a final name, each with the
// reader its kind has, so that a kill test can tell a complete file from a torn one.
//
//   reliability_check_outputs [--finished] [--same-parameters RUN_A RUN_B] PATH...
//
// After a kill (the default), the temporary files and folders of the killed writer are listed but
// allowed (the next run removes them), and so is a torn last line of an append-only log (.jsonl:
// auv-fit --resume drops it); with --finished both are failures. A file of a kind this checker
// does not know is a failure too, so that a new output cannot go unchecked.
// --same-parameters compares two runs' checkpoints parameter by parameter (bit for bit).
// Exit status: 0 when everything read back, 1 otherwise (each problem on stderr, naming the file).
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/import.h"
#include "auvnet/learn/io/fit.h"
#include "auvnet/learn/io/preset_file.h"
#include "auvnet/learn/io/trained_model.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;
namespace learn = auvnet::learn;

namespace {

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A writer's temporary name: write_atomically's ".NAME.tmpPID-N" and the checkpoint's own.
bool is_temporary(const fs::path& path) {
  const std::string name = path.filename().string();
  return geo::is_temporary_name(name, nullptr) || name == "." + learn::checkpoint_file("").filename().string() + ".tmp";
}

struct Checker {
  bool finished = false;
  std::map<std::string, int> counts;  // files read back, by kind
  std::vector<std::string> temporaries, problems, checkpoint_epochs;

  void problem(const fs::path& file, const std::string& what) { problems.push_back(file.string() + ": " + what); }

  // An append-only log: every line an object; after a kill the last may be torn (no newline).
  void check_log(const fs::path& file) {
    const std::string text = contents(file);
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      const bool last = in.peek() == std::char_traits<char>::eof();
      try {
        if (!nlohmann::json::parse(line).is_object()) problem(file, "line " + std::to_string(number) + " is not an object");
      } catch (const nlohmann::json::exception& e) {
        const bool torn = last && !text.empty() && text.back() != '\n';
        if (!torn || finished) problem(file, "line " + std::to_string(number) + " does not parse (" + e.what() + ")");
      }
    }
  }

  void check_file(const fs::path& file) {
    const std::string kind = file.extension().string();
    const std::string name = file.filename().string();
    if (name == ".lock") return;  // auv-fit's lock file: empty by design
    if (kind == ".hdf5") {
      geo::read_shape(file);  // every array, with its shapes and finiteness checked
    } else if (kind == ".json") {
      if (!nlohmann::json::parse(contents(file)).is_object()) problem(file, "is not a JSON object");
    } else if (kind == ".jsonl") {
      check_log(file);
    } else if (kind == ".png") {
      if (cv::imread(file.string(), cv::IMREAD_UNCHANGED).empty()) problem(file, "does not decode as an image");
    } else if (kind == ".obj" || kind == ".glb") {
      geo::ImportOptions options;  // an OBJ reads its MTL and its textures: none may be missing
      options.warn = [&](const std::string& warning) { problem(file, warning); };
      geo::load_mesh(file, options);
    } else if (kind == ".mtl") {
      // Read by the OBJ beside it that names it (load_mesh above); alone it is an orphan.
      bool named = false;
      for (const fs::directory_entry& other : fs::directory_iterator(file.parent_path())) {
        named = named || (other.path().extension() == ".obj" && contents(other.path()).find(name) != std::string::npos);
      }
      if (!named) problem(file, "no OBJ beside it names it");
    } else if (name == learn::checkpoint_file("").filename().string()) {
      // Checksums verified, every parameter read; its epoch tells where a killed fit had got to.
      checkpoint_epochs.push_back(file.string() + ": epoch " +
                                  std::to_string(learn::load_trained_model(file.parent_path()).epochs_done));
    } else if (kind == ".html") {
      // The results page: written whole or not at all, it ends with its closing tag.
      const std::string text = contents(file);
      const std::string end = "</html>\n";
      if (text.size() < end.size() || text.compare(text.size() - end.size(), end.size(), end) != 0) {
        problem(file, "does not end with </html>");
      }
    } else if (kind == ".toml") {
      learn::parse_learn_preset(contents(file), file);
    } else {
      problem(file, "a file of a kind this checker cannot read back");
      return;
    }
    ++counts[kind.empty() ? name : kind];
  }

  void walk(const fs::path& path) {
    if (is_temporary(path)) {
      // The unfinished file or folder of a writer that was killed: never read as output.
      temporaries.push_back(path.string());
      if (finished) problem(path, "a temporary file left behind");
      return;
    }
    if (fs::is_directory(path)) {
      for (const fs::directory_entry& entry : fs::directory_iterator(path)) walk(entry.path());
      return;
    }
    try {
      check_file(path);
    } catch (const std::exception& e) {  // each reader's error names the file and the problem
      problem(path, std::string("does not read back: ") + e.what());
    }
  }
};

// Bit-for-bit equality of two runs' model parameters and buffers (the checkpoints' bytes differ in
// the timings they keep). Prints the first differences.
int same_parameters(const fs::path& a, const fs::path& b) {
  const learn::TrainedModel first = learn::load_trained_model(a), second = learn::load_trained_model(b);
  int differing = 0, compared = 0;
  if (first.epochs_done != second.epochs_done) {
    std::fprintf(stderr, "%s: %d epochs done, %s: %d\n", a.c_str(), first.epochs_done, b.c_str(), second.epochs_done);
    ++differing;
  }
  auto compare = [&](const torch::OrderedDict<std::string, torch::Tensor>& x,
                     const torch::OrderedDict<std::string, torch::Tensor>& y) {
    for (const auto& item : x) {
      ++compared;
      const torch::Tensor* other = y.find(item.key());
      if (other == nullptr || !torch::equal(item.value(), *other)) {
        if (differing++ < 5) {
          const double gap = other == nullptr ? -1 : (item.value() - *other).abs().max().item<double>();
          std::fprintf(stderr, "%s differs (largest difference %g)\n", item.key().c_str(), gap);
        }
      }
    }
  };
  compare(first.model->named_parameters(), second.model->named_parameters());
  compare(first.model->named_buffers(), second.model->named_buffers());
  std::printf("%d tensors compared, %d differ (%s against %s)\n", compared, differing, a.c_str(), b.c_str());
  return differing == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    Checker checker;
    std::vector<fs::path> paths, runs;  // runs: the two of --same-parameters
    for (size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--finished") {
        checker.finished = true;
      } else if (args[i] == "--same-parameters") {
        if (i + 2 >= args.size()) throw std::invalid_argument("--same-parameters takes two run folders");
        runs = {args[i + 1], args[i + 2]};
        i += 2;
      } else {
        paths.emplace_back(args[i]);
      }
    }
    if (paths.empty() && runs.empty()) throw std::invalid_argument("no folder or file given");
    for (const fs::path& path : paths) {
      if (!fs::exists(path)) {
        // Killed before it made its folder: nothing to read back. A finished tool must have made it.
        if (checker.finished) throw std::invalid_argument(path.string() + ": does not exist");
        std::printf("%s: not made yet\n", path.c_str());
        continue;
      }
      checker.walk(path);
    }
    if (paths.empty()) return same_parameters(runs[0], runs[1]);
    std::string summary;
    for (const auto& [kind, count] : checker.counts) summary += " " + std::to_string(count) + " " + kind;
    std::printf("read back:%s; %zu temporaries of killed writers\n", summary.empty() ? " nothing" : summary.c_str(),
                checker.temporaries.size());
    for (const std::string& temporary : checker.temporaries) std::printf("  temporary: %s\n", temporary.c_str());
    for (const std::string& epochs : checker.checkpoint_epochs) std::printf("  checkpoint %s\n", epochs.c_str());
    for (const std::string& problem : checker.problems) std::fprintf(stderr, "problem: %s\n", problem.c_str());
    const int parameters = runs.empty() ? 0 : same_parameters(runs[0], runs[1]);
    return checker.problems.empty() && parameters == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reliability_check_outputs: %s\n", e.what());
    return 2;
  }
}
