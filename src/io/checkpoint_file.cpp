#include "io/checkpoint_file.hpp"

#include <cstdio>
#include <unistd.h>

#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/sealed_file.hpp"

namespace liq::io {

void write_checkpoint(const std::string& path, const CheckpointHeader& h, const dem::StateArchive::Blocks& blocks) {
  const std::string tmp = path + "." + std::to_string(::getpid()) + ".partial";
  try {
    {
      H5File f = H5File::create(tmp, kSealBytes);
      const H5Group root = f.root();
      root.attr("kind", std::string("liq checkpoint"));
      root.attr("key", h.key);
      root.attr("stage", h.stage);
      root.attr("cycle", h.cycle);
      root.attr("wall_seconds", h.wall_seconds);
      std::vector<std::string> names;
      const H5Group state = root.create_group("state");
      for (const auto& [name, bytes] : blocks) {
        state.write_bytes(std::to_string(names.size()), bytes);
        names.push_back(name);
      }
      root.write_strings("names", names);
    }
    seal_file(tmp, h.key);
    commit_file(tmp, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

std::string checkpoint_problem(const std::string& path, const std::string& key) {
  const std::string seal = seal_problem(path, key);
  if (!seal.empty()) return seal;
  try {
    const H5File f = H5File::open_read(path);
    if (f.root().attr_text("kind") != "liq checkpoint") return "not a checkpoint";
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

dem::StateArchive::Blocks read_checkpoint(const std::string& path, CheckpointHeader& h) {
  const H5File f = H5File::open_read(path);
  const H5Group root = f.root();
  h.key = root.attr_text("key");
  h.stage = root.attr_text("stage");
  h.cycle = root.attr_double("cycle");
  h.wall_seconds = root.attr_double("wall_seconds");
  const std::vector<std::string> names = root.read_strings("names");
  const H5Group state = root.open_group("state");
  dem::StateArchive::Blocks blocks;
  for (std::size_t k = 0; k < names.size(); ++k) blocks[names[k]] = state.read_bytes(std::to_string(k));
  return blocks;
}

}  // namespace liq::io
