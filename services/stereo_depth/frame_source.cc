#include "services/stereo_depth/frame_source.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pmesh::stereo {

FileFrameSource::FileFrameSource(std::vector<ImagePair> pairs, bool loop)
    : pairs_(std::move(pairs)), loop_(loop) {}

bool FileFrameSource::next(cv::Mat& left, cv::Mat& right) {
  if (index_ >= pairs_.size()) {
    if (!loop_ || pairs_.empty()) return false;
    index_ = 0;
  }
  const ImagePair& p = pairs_[index_++];
  left = cv::imread(p.left, cv::IMREAD_UNCHANGED);
  right = cv::imread(p.right, cv::IMREAD_UNCHANGED);
  if (left.empty()) throw std::runtime_error("cannot read image " + p.left);
  if (right.empty()) throw std::runtime_error("cannot read image " + p.right);
  return true;
}

std::vector<ImagePair> read_pair_list(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".xml" || ext == ".yml" || ext == ".yaml") return read_image_list(path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open pair list");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& name) {
    const std::filesystem::path p(name);
    return p.is_absolute() ? p.string() : (dir / p).string();
  };
  std::vector<ImagePair> pairs;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string l, r, extra;
    if (!(fields >> l)) continue;
    if (!(fields >> r) || (fields >> extra)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": want 'left right'");
    }
    pairs.push_back({resolve(l), resolve(r)});
  }
  return pairs;
}

}  // namespace pmesh::stereo
