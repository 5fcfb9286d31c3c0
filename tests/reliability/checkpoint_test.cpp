// The learner's own failures: a damaged checkpoint, a loss that turns NaN, a disk that fills up
// while a checkpoint is written.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

#include "message_of.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/trainer.h"
#include "synthetic_shapes.h"
#include "auvnet/learn/zip_checksums.h"

namespace learn = auvnet::learn;
namespace fs = std::filesystem;

using auvnet::test::message_of;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("auvnet-reliability-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

learn::Trainer small_trainer() {
  learn::TrainingOptions options;
  options.batch = {256, 32, 4};
  options.seed = 5;
  return learn::Trainer(auvnet::test::tiny_model(16), options, {{{1, {1, 0.5, 10, 10, 1}, -1}}},
                        {auvnet::test::ellipsoid("round", 600, {0.45f, 0.3f, 0.4f}, 16, 1)}, torch::kCPU);
}

std::vector<torch::Tensor> copies(const std::vector<torch::Tensor>& parameters) {
  std::vector<torch::Tensor> out;
  for (const torch::Tensor& p : parameters) out.push_back(p.detach().clone());
  return out;
}

}  // namespace

TEST(Checksums, Crc32IsTheStandardOne) {
  const std::string check = "123456789";  // the catalogue's check value for CRC-32/ISO-HDLC
  EXPECT_EQ(learn::crc32(reinterpret_cast<const unsigned char*>(check.data()), check.size()), 0xCBF43926u);
}

TEST(Checksums, ACheckpointWithOverwrittenTensorBytesIsRefused) {
  const fs::path file = scratch("damaged.pt");
  learn::Trainer trainer = small_trainer();
  trainer.save(file);
  EXPECT_NO_THROW(small_trainer().load(file));

  // 1 KB overwritten in the middle of the file: almost all of a checkpoint is tensor bytes.
  const auto size = static_cast<std::streamoff>(fs::file_size(file));
  {
    std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(size / 2);
    const std::string junk(1024, '\x5a');
    io.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  // LibTorch alone takes it (its reader does not compare checksums) ...
  torch::serialize::InputArchive unchecked;
  EXPECT_NO_THROW(unchecked.load_from(file.string()));
  // ... the trainer and the model loader refuse it, naming the file and the member.
  learn::Trainer other = small_trainer();
  const std::string message = message_of<learn::LearnError>([&] { other.load(file); });
  EXPECT_NE(message.find("damaged.pt"), std::string::npos) << message;
  EXPECT_NE(message.find("fails its CRC-32 checksum"), std::string::npos) << message;
  EXPECT_NE(message_of<learn::LearnError>([&] { learn::load_model_parameters(other.model(), file, torch::kCPU); }).find("CRC-32"),
            std::string::npos);
  fs::remove_all(file.parent_path());
}

TEST(Checksums, ATruncatedCheckpointIsRefused) {
  const fs::path file = scratch("cut.pt");
  small_trainer().save(file);
  fs::resize_file(file, fs::file_size(file) - 100);
  learn::Trainer other = small_trainer();
  EXPECT_NE(message_of<learn::LearnError>([&] { other.load(file); }).find("damaged file"), std::string::npos);
  fs::remove_all(file.parent_path());
}

TEST(NanLoss, TheStepThrowsBeforeTheWeightsChange) {
  learn::Trainer trainer = small_trainer();
  learn::TrainingShape poisoned = trainer.shapes()[0];
  poisoned.colors = poisoned.colors.clone();
  poisoned.colors.fill_(std::numeric_limits<float>::quiet_NaN());  // whichever points the batch draws
  const auto before = copies(trainer.model()->parameters());
  const std::string message = message_of<learn::LearnError>([&] { trainer.step(poisoned, {1, 0.5, 10, 10, 1}, 1); });
  EXPECT_NE(message.find("the loss is not a finite number"), std::string::npos) << message;
  EXPECT_NE(message.find("color nan"), std::string::npos) << message;
  const auto after = trainer.model()->parameters();
  for (size_t i = 0; i < before.size(); ++i) EXPECT_TRUE(torch::equal(before[i], after[i])) << "parameter " << i;
}

TEST(FullDisk, ACheckpointThatCannotBeWrittenThrowsAndLeavesNoFile) {
  const fs::path file = scratch("full.pt");
  learn::Trainer trainer = small_trainer();
  // A file size limit stands in for a full disk: writes past it fail (EFBIG, with SIGXFSZ ignored).
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit previous{};
  ::getrlimit(RLIMIT_FSIZE, &previous);
  rlimit small = previous;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = message_of<learn::LearnError>([&] { trainer.save(file); });
  ::setrlimit(RLIMIT_FSIZE, &previous);
  EXPECT_NE(message.find("cannot write the checkpoint"), std::string::npos) << message;
  size_t left = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(file.parent_path())) ++left;
  EXPECT_EQ(left, 0u);
  fs::remove_all(file.parent_path());
}
