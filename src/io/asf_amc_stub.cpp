// Placeholder until the ASF/AMC reader lands.
#include <stdexcept>

#include "io/asf_amc.hpp"

namespace mocapkf::io {
motion::Skeleton read_asf(const std::filesystem::path&) { throw std::logic_error("ASF reader not implemented yet"); }
motion::Skeleton parse_asf(std::string_view, std::string_view) { throw std::logic_error("ASF reader not implemented yet"); }
motion::Clip read_amc(const std::filesystem::path&, const motion::Skeleton&) { throw std::logic_error("AMC reader not implemented yet"); }
motion::Clip parse_amc(std::string_view, std::string_view, const motion::Skeleton&) { throw std::logic_error("AMC reader not implemented yet"); }
}  // namespace mocapkf::io
