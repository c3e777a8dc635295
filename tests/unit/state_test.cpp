// A run continued from a written state has the same bits as the uninterrupted one, also when it
// continues on another kernel path and thread count: every ordered pair of the paths the CPU runs.
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "../../bench/scenes.hpp"
#include "../support/scenes.hpp"

namespace dem::test {
namespace {

World bed(KernelPath path, int threads) {
  bench::DenseBedSpec spec;
  spec.particles = 3000;
  spec.hatched_plate = true;  // pair, wall and plate contacts all carry history
  spec.path = path;
  spec.threads = threads;
  return bench::make_dense_bed(spec);
}

TEST(State, ContinuedRunEqualsTheUninterruptedOneAcrossEveryPairOfKernelPaths) {
  // every kernel path this CPU runs (a path it lacks is clamped, which kernel_path_name shows):
  // saved on each, continued on each other one (and on another thread count), the same bits as
  // the uninterrupted run on the saving path, with the same contacts (their history carried over)
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 2);
  std::vector<KernelPath> paths;
  const std::pair<KernelPath, const char*> all[] = {{KernelPath::reference, "reference"},
                                                    {KernelPath::sse2, "sse2"},
                                                    {KernelPath::avx2, "avx2"},
                                                    {KernelPath::avx512, "avx512"}};
  for (const auto& [path, name] : all)
    if (bed(path, 1).kernel_path_name() == name) paths.push_back(path);
  ASSERT_GE(paths.size(), 2u);  // reference and sse2 run on every x86-64
  std::printf("[state] %zu kernel paths, %zu ordered pairs\n", paths.size(), paths.size() * (paths.size() - 1));
  for (std::size_t from = 0; from < paths.size(); ++from) {
    const int threads = 1 + static_cast<int>(from % 2);
    World a = bed(paths[from], threads);
    ASSERT_TRUE(a.advance_steps(400).ok());
    std::stringstream state;
    ASSERT_TRUE(a.write_state(state).ok());
    const std::string saved = state.str();
    const std::uint64_t contacts_at_save = a.contacts().size();
    ASSERT_GT(contacts_at_save, 100u);
    ASSERT_TRUE(a.advance_steps(400).ok());
    const std::uint64_t uninterrupted = a.state_hash();
    for (std::size_t to = 0; to < paths.size(); ++to) {
      if (to == from) continue;
      World b = bed(paths[to], 3 - threads);
      std::stringstream in(saved);
      ASSERT_TRUE(b.read_state(in).ok());
      EXPECT_EQ(b.step(), 400u);
      EXPECT_EQ(b.contacts().size(), contacts_at_save);
      ASSERT_TRUE(b.advance_steps(400).ok());
      EXPECT_EQ(b.state_hash(), uninterrupted)
          << "saved on " << a.kernel_path_name() << ", continued on " << b.kernel_path_name();
      EXPECT_EQ(b.contacts().size(), a.contacts().size());
    }
  }
}

TEST(State, BadStatesAreRefused) {
  World w = bed(KernelPath::automatic, 1);
  std::stringstream garbage("not a state");
  EXPECT_NE(w.read_state(garbage).message.find("bad magic"), std::string::npos);
  std::stringstream full;
  ASSERT_TRUE(w.write_state(full).ok());
  std::string bytes = full.str();
  std::stringstream truncated(bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(w.read_state(truncated).message.find("truncated"), std::string::npos);
  WorldConfig cfg;
  World other = must(World::create(cfg));  // no materials, no walls
  std::stringstream again(bytes);
  EXPECT_NE(other.read_state(again).message.find("materials"), std::string::npos);
}

TEST(State, DamagedOrOlderStatesAreRefusedAndTheWorldIsLeftAsItWas) {
  World w = bed(KernelPath::automatic, 1);
  ASSERT_TRUE(w.advance_steps(50).ok());
  const std::uint64_t before = w.state_hash();
  std::stringstream full;
  ASSERT_TRUE(w.write_state(full).ok());
  const std::string bytes = full.str();
  ASSERT_EQ(bytes.substr(0, 8), "DEMSTAT3");  // format 3: versioned, with a checksum and its layout by name
  for (std::size_t at :
       {std::size_t{40}, bytes.size() / 2, bytes.size() - 1}) {  // one flipped byte anywhere in the body
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x01);
    std::stringstream in(damaged);
    EXPECT_NE(w.read_state(in).message.find("damaged"), std::string::npos) << "byte " << at;
    EXPECT_EQ(w.state_hash(), before);
  }
  std::string layout = bytes;  // a header whose layout signature is not its body's
  layout[16] = static_cast<char>(layout[16] ^ 0x01);
  std::stringstream other_layout(layout);
  EXPECT_NE(w.read_state(other_layout).message.find("layout signature"), std::string::npos);
  for (const char v : {'1', '2'}) {
    std::string old = bytes;
    old[7] = v;
    std::stringstream older(old);
    EXPECT_NE(w.read_state(older).message.find(std::string("older version (state format ") + v), std::string::npos);
  }
  EXPECT_EQ(w.state_hash(), before);
  std::stringstream good(bytes);
  EXPECT_TRUE(w.read_state(good).ok());
  EXPECT_EQ(w.state_hash(), before);
}

/// FNV-1a as the state format defines it (64-bit, offset 14695981039346656037, prime 1099511628211).
std::uint64_t fnv1a_of(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A state written by a build whose contact rows have another column (a law part's history added,
// renamed or resized) is refused before anything is read, naming the first column that differs.
// The other build's file is made from this one's: the description at the body's start is edited
// (one column renamed, one removed, one added) and the header re-sealed (signature, length and
// checksum), so only the layout differs.
TEST(State, AStateOfAnotherColumnLayoutIsRefusedNamingTheColumn) {
  World w = bed(KernelPath::automatic, 1);
  ASSERT_TRUE(w.advance_steps(20).ok());
  const std::uint64_t before = w.state_hash();
  std::stringstream full;
  ASSERT_TRUE(w.write_state(full).ok());
  const std::string bytes = full.str();
  std::uint64_t length = 0;
  std::memcpy(&length, bytes.data() + 40, 8);
  const std::string description = bytes.substr(48, length);
  ASSERT_NE(description.find("row.spring_x/8,"), std::string::npos) << description;
  struct Edit {
    std::string from, to, expected;
  };
  for (const Edit& e :
       {Edit{"row.spring_x/8,", "row.rolling_x/8,", "'row.rolling_x/8' there and 'row.spring_x/8' here"},
        Edit{"row.impulse/8,", "", "'row.peak_x/8' there and 'row.impulse/8' here"},
        Edit{"row.uw_z/8,", "row.uw_z/8,row.bridge_volume/8,", "'row.bridge_volume/8' there"}}) {
    std::string d = description;
    d.replace(d.find(e.from), e.from.size(), e.to);
    std::string body = bytes.substr(40);
    const std::uint64_t n = d.size();
    body.replace(0, 8 + length, std::string(reinterpret_cast<const char*>(&n), 8) + d);
    std::string other = bytes.substr(0, 40) + body;
    const std::uint64_t signature = fnv1a_of(d), body_bytes = body.size(), checksum = fnv1a_of(body);
    std::memcpy(other.data() + 16, &signature, 8);
    std::memcpy(other.data() + 24, &body_bytes, 8);
    std::memcpy(other.data() + 32, &checksum, 8);
    std::stringstream in(other);
    const std::string message = w.read_state(in).message;
    EXPECT_NE(message.find("columns differ"), std::string::npos) << message;
    EXPECT_NE(message.find(e.expected), std::string::npos) << message;
    EXPECT_EQ(w.state_hash(), before);
  }
  std::stringstream good(bytes);
  EXPECT_TRUE(w.read_state(good).ok());
  EXPECT_EQ(w.state_hash(), before);
}

}  // namespace
}  // namespace dem::test
