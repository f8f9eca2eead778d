// The KIT-ML release (folder and zip) and HumanML3D-style folder loaders.
#include <gtest/gtest.h>
#include <zip.h>

#include <fstream>

#include "jl2p/data/humanml3d.hpp"
#include "jl2p/data/kit_release.hpp"
#include "jl2p/motion/resample.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/shared_data.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/npy.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string error_of(const std::function<void()>& action) {
  return testing::input_error_of(action);
}

TEST(KitRelease, LoadsAFolderAndTheSameFilesFromAZip) {
  JL2P_REQUIRE_SHARED_DATA(data);
  testing::TempDir dir;
  const std::string xml = read_file(data / "kit-ml/00001_mmm.xml");
  write_text(dir / "release/2017/00001_mmm.xml", xml);
  write_text(dir / "release/2017/00001_annotations.json",
             R"(["A person is walking forwards.", "walking"])");
  write_text(dir / "release/2017/00001_meta.json", R"({"nb_annotations": 2})");
  write_text(dir / "release/README.txt", "not a motion");
  const MmmModel model = load_mmm_model(data / "kit-ml/mmm_reference_model.xml");

  std::vector<KitReleaseSample> from_folder;
  const KitReleaseFiles folder = KitReleaseFiles::open(dir / "release");
  EXPECT_EQ(folder.ids(), std::vector<std::string>{"00001"});
  for_each_kit_release_sample(folder, model, KitScale::kSubjectHeight,
                              [&](KitReleaseSample&& s) { from_folder.push_back(std::move(s)); });
  ASSERT_EQ(from_folder.size(), 1u);
  EXPECT_EQ(from_folder[0].motion.frame_count(), 378);
  EXPECT_EQ(from_folder[0].sentences,
            (std::vector<std::string>{"A person is walking forwards.", "walking"}));

  // The same files in a zip, under a sub-folder.
  int code = 0;
  zip_t* archive = zip_open((dir / "release.zip").c_str(), ZIP_CREATE | ZIP_EXCL, &code);
  ASSERT_NE(archive, nullptr);
  for (const std::string name : {"00001_mmm.xml", "00001_annotations.json", "00001_meta.json"}) {
    const std::string bytes = read_file(dir / "release/2017" / name);
    void* copy = std::malloc(bytes.size());
    std::memcpy(copy, bytes.data(), bytes.size());
    zip_source_t* source = zip_source_buffer(archive, copy, bytes.size(), 1);
    ASSERT_GE(zip_file_add(archive, ("kit/" + name).c_str(), source, 0), 0);
  }
  ASSERT_EQ(zip_close(archive), 0);
  std::vector<KitReleaseSample> from_zip;
  for_each_kit_release_sample(KitReleaseFiles::open(dir / "release.zip"), model,
                              KitScale::kSubjectHeight,
                              [&](KitReleaseSample&& s) { from_zip.push_back(std::move(s)); });
  ASSERT_EQ(from_zip.size(), 1u);
  EXPECT_EQ(from_zip[0].motion.positions(), from_folder[0].motion.positions());
  EXPECT_EQ(from_zip[0].meta_json, R"({"nb_annotations": 2})");

  // A missing annotation file and a broken one are named.
  std::filesystem::remove(dir / "release/2017/00001_meta.json");
  EXPECT_EQ(error_of([&] {
              for_each_kit_release_sample(KitReleaseFiles::open(dir / "release"), model,
                                          KitScale::kSubjectHeight, [](KitReleaseSample&&) {});
            }),
            (dir / "release/00001_meta.json").string() + ": missing from the KIT-ML release");
  write_text(dir / "release/2017/00001_meta.json", "{}");
  write_text(dir / "release/2017/00001_annotations.json", R"(["ok", 3])");
  EXPECT_EQ(error_of([&] {
              for_each_kit_release_sample(KitReleaseFiles::open(dir / "release"), model,
                                          KitScale::kSubjectHeight, [](KitReleaseSample&&) {});
            }),
            (dir / "release/2017/00001_annotations.json").string() + ": [1]: expected a string");
  EXPECT_NE(error_of([&] {
              KitReleaseFiles::open(dir / "release/README.txt");
            }).find("not a KIT-ML release folder or readable zip"),
            std::string::npos);
  EXPECT_NE(
      error_of([&] { KitReleaseFiles::open(dir / "nothing"); }).find("no such file or directory"),
      std::string::npos);
}

TEST(Humanml3d, LoadsJointsTextsAndSplits) {
  JL2P_REQUIRE_SHARED_DATA(data);
  testing::TempDir dir;
  // new_joints/00001.npy as HumanML3D stores KIT: 12.5 Hz, mm, float32.
  const MmmModel model = load_mmm_model(data / "kit-ml/mmm_reference_model.xml");
  const Motion walk =
      subsample(kit_motion_from_mmm(model, load_mmm_motion(data / "kit-ml/00001_mmm.xml"),
                                    KitScale::kSubjectHeight, "00001"),
                8);
  std::vector<double> values(walk.positions().data(),
                             walk.positions().data() + walk.positions().size());
  write_text(dir / "kit/new_joints/00001.npy",
             npy_bytes({static_cast<std::size_t>(walk.frame_count()), 21, 3}, values, true));
  write_text(dir / "kit/texts/00001.txt",
             "a person walks forward.#a/DET person/NOUN walk/VERB forward/ADV#0.0#0.0\n"
             "someone takes steps#someone/PRON take/VERB step/NOUN#0.5#2.0\n");
  write_text(dir / "kit/train.txt", "00001\n");
  write_text(dir / "kit/test.txt", "00002\n00003\n");

  EXPECT_EQ(humanml3d_ids(dir / "kit"), std::vector<std::string>{"00001"});
  const Humanml3dSample sample = load_humanml3d_sample(dir / "kit", "00001", {});
  EXPECT_EQ(sample.motion.frame_count(), 48);
  EXPECT_DOUBLE_EQ(sample.motion.fps(), 12.5);
  EXPECT_LT((sample.motion.positions() - walk.positions()).cwiseAbs().maxCoeff(),
            1e-3);  // float32 of mm
  ASSERT_EQ(sample.annotations.size(), 2u);
  EXPECT_EQ(sample.annotations[0].text, "a person walks forward.");
  EXPECT_DOUBLE_EQ(sample.annotations[0].end_s, 47 / 12.5);  // 0#0: the whole motion
  EXPECT_DOUBLE_EQ(sample.annotations[1].start_s, 0.5);
  const auto splits = read_split_files(dir / "kit", {"train", "val", "test"});
  EXPECT_EQ(splits.at("train"), std::vector<std::string>{"00001"});
  EXPECT_EQ(splits.at("test"), (std::vector<std::string>{"00002", "00003"}));
  EXPECT_FALSE(splits.contains("val"));

  write_text(dir / "kit/val.txt", "00003\n");
  EXPECT_EQ(
      error_of([&] {
        read_split_files(dir / "kit", {"train", "val", "test"});
      }),
      (dir / "kit/test.txt").string() + ":2: id '00003' is in more than one split (or twice)");
  EXPECT_EQ(error_of([&] { parse_humanml3d_texts("walks#x#0.0\n", "7", 1.0, "t.txt"); }),
            "t.txt:1: expected 'caption#tokens#start#end', got 3 '#'-separated fields");
  EXPECT_EQ(error_of([&] { parse_humanml3d_texts("walks#x#0.0#nan\n", "7", 1.0, "t.txt"); }),
            "t.txt:1: end: 'nan' is not a time in seconds >= 0");
  write_text(dir / "kit/new_joints/00002.npy",
             npy_bytes({4, 20, 3}, std::vector<double>(240, 0.0), false));
  EXPECT_EQ(error_of([&] { load_humanml3d_sample(dir / "kit", "00002", {}); }),
            (dir / "kit/new_joints/00002.npy").string() +
                ": shape (4, 20, 3) is not (frames >= 1, 21, 3)");
  write_text(dir / "kit/new_joints/00003.npy",
             npy_bytes({2, 21, 3}, std::vector<double>(126, 1.0), false));
  EXPECT_NE(error_of([&] {
              load_humanml3d_sample(dir / "kit", "00003", {});
            }).find("texts/00003.txt: no such file"),
            std::string::npos);
}

}  // namespace
}  // namespace jl2p
