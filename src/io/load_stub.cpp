// Placeholder until the loader lands.
#include <stdexcept>

#include "io/load.hpp"

namespace mocapkf::io {
motion::Clip load_clip(const std::filesystem::path&, const LoadOptions&) { throw std::logic_error("loader not implemented yet"); }
std::filesystem::path find_asf_for(const std::filesystem::path&) { throw std::logic_error("loader not implemented yet"); }
motion::Format format_of(const std::filesystem::path&) { throw std::logic_error("loader not implemented yet"); }
}  // namespace mocapkf::io
