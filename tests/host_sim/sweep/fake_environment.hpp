#pragma once
// An environment of the test's own for code that reads variables through a getenv-like
// function (host_sim/sweep/shard.hpp's Environment): a Slurm array task without one.

#include <map>
#include <memory>
#include <string>

#include "host_sim/sweep/shard.hpp"

namespace mitpar::sweep::testing {

inline Environment environment(std::map<std::string, std::string> vars = {}) {
    auto held = std::make_shared<std::map<std::string, std::string>>(std::move(vars));
    return [held](const char* name) -> const char* {
        const auto it = held->find(name);
        return it == held->end() ? nullptr : it->second.c_str();
    };
}

}  // namespace mitpar::sweep::testing
