// Placeholder until the 'optimal' selector lands.
#include <stdexcept>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {
std::unique_ptr<Selector> make_optimal_selector() { throw std::logic_error("the 'optimal' selector is not implemented yet"); }
}  // namespace mocapkf::keyframes
