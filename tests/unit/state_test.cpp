// A run continued from a written state has the same bits as the uninterrupted one, also when it
// continues on another kernel path and thread count: every ordered pair of the paths the CPU runs.
#include <cstdio>
#include <sstream>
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
  ASSERT_EQ(bytes.substr(0, 8), "DEMSTAT2");  // format 2: versioned, with a checksum
  for (std::size_t at :
       {std::size_t{40}, bytes.size() / 2, bytes.size() - 1}) {  // one flipped byte anywhere in the body
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x01);
    std::stringstream in(damaged);
    EXPECT_NE(w.read_state(in).message.find("damaged"), std::string::npos) << "byte " << at;
    EXPECT_EQ(w.state_hash(), before);
  }
  std::string layout = bytes;  // a header of another build's column layout
  layout[16] = static_cast<char>(layout[16] ^ 0x01);
  std::stringstream other_layout(layout);
  EXPECT_NE(w.read_state(other_layout).message.find("columns differ"), std::string::npos);
  std::string old = bytes;
  old[7] = '1';
  std::stringstream older(old);
  EXPECT_NE(w.read_state(older).message.find("older version"), std::string::npos);
  std::stringstream good(bytes);
  EXPECT_TRUE(w.read_state(good).ok());
  EXPECT_EQ(w.state_hash(), before);
}

}  // namespace
}  // namespace dem::test
