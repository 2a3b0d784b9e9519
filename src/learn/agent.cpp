// The two agents the Learner chooses between, compiled once here.
#include "agent.hpp"

namespace heed::learn {

template class Agent<DenseTopTable>;
template class Agent<HashedTopTable>;

}  // namespace heed::learn
