#include "dem/state_archive.hpp"

#include <stdexcept>

namespace liq::dem {

void StateArchive::put(const std::string& name, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  auto [it, fresh] = blocks_.emplace(prefix_ + name, std::vector<char>(p, p + n));
  if (!fresh) throw std::logic_error("checkpoint: the state '" + prefix_ + name + "' is listed twice");
}

const std::vector<char>& StateArchive::get(const std::string& name, std::size_t size) const {
  const auto it = blocks_.find(prefix_ + name);
  if (it == blocks_.end())
    throw std::runtime_error("checkpoint: it holds no state '" + prefix_ + name + "'");
  if (size != std::size_t(-1) && it->second.size() != size)
    throw std::runtime_error("checkpoint: the state '" + prefix_ + name + "' has " + std::to_string(it->second.size()) +
                             " bytes, expected " + std::to_string(size));
  return it->second;
}

void StateArchive::throw_size(const std::string& name, std::size_t got, std::size_t want) const {
  throw std::runtime_error("checkpoint: the state '" + prefix_ + name + "' has " + std::to_string(got) +
                           " bytes, not a multiple of " + std::to_string(want));
}

}  // namespace liq::dem
