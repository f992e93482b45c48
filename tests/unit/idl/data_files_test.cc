// Where programs find their shipped data: PMESH_DATA_DIR, else next to the executable.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "idl/service/data_files.h"

namespace pmesh {
namespace {
namespace fs = std::filesystem;

class DataFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pmesh_data_files_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "worlds");
    std::ofstream(dir_ / "worlds" / "corridor.yaml") << "name: corridor\n";
    ::setenv("PMESH_DATA_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("PMESH_DATA_DIR");
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(DataFiles, ANameAloneIsFoundInItsKindsFolder) {
  EXPECT_EQ(resolve_data_file("corridor.yaml", "worlds", "--world"),
            dir_ / "worlds" / "corridor.yaml");
}

TEST_F(DataFiles, ASourceTreePathFallsBackToItsFileName) {
  EXPECT_EQ(resolve_data_file("sim_ode/worlds/corridor.yaml", "worlds", "--world"),
            dir_ / "worlds" / "corridor.yaml");
}

TEST_F(DataFiles, AnExistingPathIsTakenAsGiven) {
  const fs::path own = dir_ / "mine.yaml";
  std::ofstream(own) << "x\n";
  EXPECT_EQ(resolve_data_file(own.string(), "worlds", "--world"), own);
}

TEST_F(DataFiles, AMissingFileNamesTheFlagAndWhereItLooked) {
  try {
    resolve_data_file("nowhere.yaml", "worlds", "--world");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--world nowhere.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find((dir_ / "worlds").string()), std::string::npos) << what;
  }
}

TEST(DataDir, WithoutTheVariableItIsBesideTheExecutable) {
  ::unsetenv("PMESH_DATA_DIR");
  EXPECT_EQ(data_dir().filename(), "pioneer-mesh");
  EXPECT_EQ(data_dir().parent_path().filename(), "share");
}

}  // namespace
}  // namespace pmesh
