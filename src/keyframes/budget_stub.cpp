// Placeholder until the 'budget' selector lands.
#include <stdexcept>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {
std::unique_ptr<Selector> make_budget_selector() { throw std::logic_error("the 'budget' selector is not implemented yet"); }
}  // namespace mocapkf::keyframes
