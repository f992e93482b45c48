// The POSIX I/O layer on pipes and socket pairs: what each IoStatus means.
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "idl/posix/fd_io.h"
#include "idl/posix/unique_fd.h"

namespace pmesh::posix {
namespace {

struct Pair {
  UniqueFd a, b;
};

Pair socket_pair() {
  int fds[2];
  EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0, fds), 0);
  return {UniqueFd(fds[0]), UniqueFd(fds[1])};
}

TEST(UniqueFd, ClosesWhatItHolds) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  { UniqueFd owned(fds[0]); }
  EXPECT_EQ(::fcntl(fds[0], F_GETFD), -1);  // closed
  UniqueFd moved(fds[1]);
  UniqueFd target(std::move(moved));
  EXPECT_FALSE(moved.valid());
  EXPECT_EQ(target.get(), fds[1]);
}

TEST(FdIo, ReadsWhatIsThereAndSaysWhenNothingIs) {
  Pair p = socket_pair();
  std::array<uint8_t, 8> buffer{};
  EXPECT_EQ(read_some(p.a.get(), buffer, ZeroRead::EndOfStream).status, IoStatus::WouldBlock);
  const std::vector<uint8_t> bytes{1, 2, 3};
  const IoResult w = write_fully(p.b.get(), bytes, 100, Channel::Socket);
  ASSERT_TRUE(w.ok()) << w.error;
  EXPECT_EQ(w.bytes, 3u);
  const IoResult r = read_some(p.a.get(), buffer, ZeroRead::EndOfStream);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.bytes, 3u);
  EXPECT_EQ(buffer[2], 3);
}

TEST(FdIo, EndOfStreamIsAHangUpOnSocketsButNotOnTerminals) {
  Pair p = socket_pair();
  p.b.reset();
  std::array<uint8_t, 8> buffer{};
  const IoResult eof = read_some(p.a.get(), buffer, ZeroRead::EndOfStream);
  EXPECT_EQ(eof.status, IoStatus::HungUp);
  EXPECT_EQ(eof.error, "closed by the other end");
  EXPECT_EQ(read_some(p.a.get(), buffer, ZeroRead::NothingYet).status, IoStatus::WouldBlock);
}

TEST(FdIo, WritingToAPeerThatWentAwayIsAHangUpNotASignal) {
  Pair p = socket_pair();
  p.b.reset();
  const std::vector<uint8_t> bytes{1};
  const IoResult r = write_some(p.a.get(), bytes, Channel::Socket);
  EXPECT_EQ(r.status, IoStatus::HungUp);
  EXPECT_NE(r.error.find("write failed"), std::string::npos) << r.error;
}

TEST(FdIo, AFullPipeTimesOutInsteadOfBlocking) {
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_NONBLOCK), 0);
  UniqueFd read_end(fds[0]), write_end(fds[1]);
  const std::vector<uint8_t> big(4 << 20, 0x55);  // far more than a pipe holds
  const IoResult r = write_fully(write_end.get(), big, 20, Channel::Other);
  EXPECT_EQ(r.status, IoStatus::Failed);
  EXPECT_GT(r.bytes, 0u);
  EXPECT_LT(r.bytes, big.size());
  EXPECT_NE(r.error.find("timed out"), std::string::npos) << r.error;
}

TEST(FdIo, ABadDescriptorFails) {
  std::array<uint8_t, 4> buffer{};
  const IoResult r = read_some(-1, buffer, ZeroRead::EndOfStream);
  EXPECT_EQ(r.status, IoStatus::Failed);
  EXPECT_NE(r.error.find("read failed"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace pmesh::posix
