// Lookup + insert into the state table, against a linear scan written the thesis' way
// (Appendix D best_move / insert_new_data: walk the list until number_of_visits == 0,
// comparing the five indices), at 300 and 10,000 stored states. Prints a side-by-side
// table with the ratio after the usual Google Benchmark output.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "learner/random.hpp"
#include "learner/state_table.hpp"

namespace {

using namespace mitpar::learner;

constexpr std::size_t kBenchCapacity = 16384;

struct ThesisEntry {
    int index[5];
    int corrective_move[10];
    int number_of_visits;
};

// The thesis' data_array, with the end marker entry after the last state.
class ThesisList {
  public:
    explicit ThesisList(std::size_t capacity) : data_(capacity + 1) {}

    void insert(const StateKey& key, int move) {
        std::size_t j = 0;
        while (data_[j].number_of_visits != 0) {
            bool match = true;
            for (int n = 0; match && n < 5; ++n) {
                match = data_[j].index[n] == key.index[n];
            }
            if (match) {
                const int k = data_[j].number_of_visits++;
                data_[j].corrective_move[k % 10] = move;
                return;
            }
            ++j;
        }
        for (int n = 0; n < 5; ++n) {
            data_[j].index[n] = key.index[n];
        }
        data_[j].corrective_move[0] = move;
        data_[j].number_of_visits = 1;
    }

    int visits(const StateKey& key) const {
        for (std::size_t j = 0; data_[j].number_of_visits != 0; ++j) {
            if (data_[j].index[0] == key.index[0] && data_[j].index[1] == key.index[1] &&
                data_[j].index[2] == key.index[2] && data_[j].index[3] == key.index[3] &&
                data_[j].index[4] == key.index[4]) {
                return data_[j].number_of_visits;
            }
        }
        return 0;
    }

  private:
    std::vector<ThesisEntry> data_;
};

// Distinct 5-index states, 6 levels each (6^5 = 7,776), then 10 levels for more.
std::vector<StateKey> keys(std::size_t n) {
    std::vector<StateKey> out;
    const int levels = n <= 7776 ? 6 : 10;
    for (std::size_t i = 0; out.size() < n; ++i) {
        StateKey k;
        k.count = 5;
        std::size_t v = i;
        for (int d = 0; d < 5; ++d) {
            k.index[static_cast<std::size_t>(d)] = static_cast<std::int16_t>(v % levels);
            v /= levels;
        }
        out.push_back(k);
    }
    // Shuffle so that insertion order is not the hash order.
    Random r(1);
    for (std::size_t i = out.size(); i > 1; --i) {
        std::swap(out[i - 1], out[r.next_u32() % i]);
    }
    return out;
}

// The states to touch, drawn up front so that the timed loop holds no division.
std::vector<std::uint32_t> order(std::size_t n) {
    std::vector<std::uint32_t> out(4096);
    Random r(2);
    for (std::uint32_t& i : out) {
        i = static_cast<std::uint32_t>(r.next_u32() % n);
    }
    return out;
}

// The operation timed: look the state up (best_move) then store a distance
// (insert_new_data) for a state already in the table.
void BM_HashedTable(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<StateKey> k = keys(n);
    auto table = std::make_unique<FixedStateTable<kBenchCapacity>>();
    for (const StateKey& key : k) {
        table->record_distance(key, 1);
    }
    const std::vector<std::uint32_t> touch = order(n);
    std::size_t t = 0;
    for (auto _ : state) {
        const StateKey& key = k[touch[t++ & 4095]];
        const StateEntry* e = table->find(key);
        benchmark::DoNotOptimize(e);
        benchmark::DoNotOptimize(table->record_distance(key, 3));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_ThesisLinearScan(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<StateKey> k = keys(n);
    ThesisList list(kBenchCapacity);
    for (const StateKey& key : k) {
        list.insert(key, 1);
    }
    const std::vector<std::uint32_t> touch = order(n);
    std::size_t t = 0;
    for (auto _ : state) {
        const StateKey& key = k[touch[t++ & 4095]];
        benchmark::DoNotOptimize(list.visits(key));
        list.insert(key, 3);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

BENCHMARK(BM_HashedTable)->Arg(300)->Arg(10000);
BENCHMARK(BM_ThesisLinearScan)->Arg(300)->Arg(10000);

// Collects ns/op per (benchmark, states) while the console reporter prints as usual.
class RatioReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            const std::string name = run.benchmark_name();
            if (name.find("_stddev") != std::string::npos ||
                name.find("_cv") != std::string::npos) {
                continue;  // a ratio of spreads means nothing
            }
            const auto slash = name.find('/');
            const double ns = run.GetAdjustedRealTime();  // default unit: ns
            results_[name.substr(slash + 1)][name.substr(0, slash)] = ns;
        }
        ConsoleReporter::ReportRuns(runs);
    }

    void print_ratios() const {
        std::printf("\nlookup + insert, ns per operation\n");
        std::printf("%10s %14s %14s %10s\n", "states", "hashed", "thesis scan", "ratio");
        for (const auto& [states, row] : results_) {
            const auto h = row.find("BM_HashedTable");
            const auto t = row.find("BM_ThesisLinearScan");
            if (h == row.end() || t == row.end()) {
                continue;
            }
            std::printf("%10s %14.1f %14.1f %9.1fx\n", states.c_str(), h->second, t->second,
                        t->second / h->second);
        }
    }

  private:
    std::map<std::string, std::map<std::string, double>> results_;
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
    return 0;
}
