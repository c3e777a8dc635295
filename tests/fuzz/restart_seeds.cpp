// Writes seed states for restart_fuzz into a folder: the vessel of restart_world.hpp right after
// filling, settling (pellets on the plate, pair/wall/plate contacts with history) and spinning.
#include <cstdio>
#include <fstream>
#include <string>

#include "restart_world.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  int written = 0;
  auto save = [&](const dem::World& w, const std::string& name) {
    std::ofstream f(dir + "/" + name, std::ios::binary | std::ios::trunc);
    if (!w.write_state(f).ok() || !f) {
      std::fprintf(stderr, "cannot write %s/%s\n", dir.c_str(), name.c_str());
      std::exit(1);
    }
    ++written;
  };
  for (double load_g : {0.2, 1.0}) {
    const spheronizer::Config c = dem::fuzz::restart_config(load_g);
    auto v = spheronizer::build_vessel(c);
    if (!v.ok() || !spheronizer::fill(*v, c).ok()) {
      std::fprintf(stderr, "cannot build the vessel\n");
      return 1;
    }
    const std::string tag = "load" + std::to_string(static_cast<int>(load_g * 10)) + "dg_";
    save(v->world, tag + "filled.bin");
    (void)v->world.advance(0.15);
    save(v->world, tag + "settled.bin");
    (void)v->world.set_wall_angular_velocity(v->plate, 50.0);
    (void)v->world.advance(0.02);
    save(v->world, tag + "spinning.bin");
  }
  std::printf("wrote %d seed states into %s\n", written, dir.c_str());
  return 0;
}
