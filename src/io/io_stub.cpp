// Placeholder until the BVH and ASF/AMC readers land.
#include <stdexcept>

#include "io/asf_amc.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"

namespace mocapkf::io {
motion::Clip read_bvh(const std::filesystem::path&) { throw std::logic_error("BVH reader not implemented yet"); }
motion::Clip parse_bvh(std::string_view, std::string_view) { throw std::logic_error("BVH reader not implemented yet"); }
motion::Skeleton parse_bvh_header(std::string_view, std::string_view, int&, double&) { throw std::logic_error("BVH reader not implemented yet"); }
void write_bvh(const motion::Clip&, std::ostream&, const BvhWriteOptions&) { throw std::logic_error("BVH writer not implemented yet"); }
void write_bvh_file(const motion::Clip&, const std::filesystem::path&, const BvhWriteOptions&) { throw std::logic_error("BVH writer not implemented yet"); }
motion::Skeleton read_asf(const std::filesystem::path&) { throw std::logic_error("ASF reader not implemented yet"); }
motion::Skeleton parse_asf(std::string_view, std::string_view) { throw std::logic_error("ASF reader not implemented yet"); }
motion::Clip read_amc(const std::filesystem::path&, const motion::Skeleton&) { throw std::logic_error("AMC reader not implemented yet"); }
motion::Clip parse_amc(std::string_view, std::string_view, const motion::Skeleton&) { throw std::logic_error("AMC reader not implemented yet"); }
motion::Clip load_clip(const std::filesystem::path&, const LoadOptions&) { throw std::logic_error("loader not implemented yet"); }
std::filesystem::path find_asf_for(const std::filesystem::path&) { throw std::logic_error("loader not implemented yet"); }
motion::Format format_of(const std::filesystem::path&) { throw std::logic_error("loader not implemented yet"); }
}  // namespace mocapkf::io
