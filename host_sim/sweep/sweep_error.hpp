#pragma once
// What a sweep throws for bad input (a seed list, an experiment, a shard, a sweep file, a
// folder that holds another series) and for a sweep folder merge cannot read. The message
// names what was wrong; `mitpar-sim sweep` and `merge` print it after their name.

#include <stdexcept>

namespace mitpar::sweep {

class SweepError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace mitpar::sweep
