// Placeholder until the 'amplitude' selector lands.
#include <stdexcept>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {
std::unique_ptr<Selector> make_amplitude_selector() { throw std::logic_error("the 'amplitude' selector is not implemented yet"); }
}  // namespace mocapkf::keyframes
