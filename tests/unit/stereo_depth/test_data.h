// Where the OpenCV sample images are (Debian's opencv-doc), decompressed into a temporary
// folder when the package ships them gzipped.
#pragma once

#include <filesystem>
#include <string>

namespace pmesh::stereo::testing {

// Path of an opencv-doc example data file, e.g. data_file("aloeL.jpg"); empty if missing.
inline std::string data_file(const std::string& name) {
  const std::filesystem::path dir = "/usr/share/doc/opencv-doc/examples/data";
  if (std::filesystem::exists(dir / name)) return (dir / name).string();
  const std::filesystem::path gz = dir / (name + ".gz");
  if (!std::filesystem::exists(gz)) return {};
  const std::filesystem::path out_dir =
      std::filesystem::temp_directory_path() / "pmesh-opencv-data";
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path out = out_dir / name;
  if (!std::filesystem::exists(out)) {
    const std::string cmd = "gzip -dc '" + gz.string() + "' > '" + out.string() + "'";
    if (std::system(cmd.c_str()) != 0) return {};
  }
  return out.string();
}

}  // namespace pmesh::stereo::testing
