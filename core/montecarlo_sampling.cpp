// Monte Carlo: the samples drawn block by block, from counter-based generators, on threads.
#include "montecarlo_internal.h"

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>

namespace crashspeed::monteCarlo {
namespace {

constexpr int kMaxRejections = 10000;  // truncated-normal draws per sample
// Truncated-normal draws per sample on average over a block. Each normal input
// alone has at least 1e-3 of its mass inside its range (validate()), but
// together they may have almost none; without this budget every sample would
// then make kMaxRejections draws (minutes for --mc 100000).
constexpr std::uint64_t kMeanRejections = 1000;

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

// xoshiro256**: fast, and the same sequence on every platform.
class Generator {
  public:
    Generator(std::uint64_t seed, std::uint64_t block) {
        std::uint64_t state = seed ^ (block * 0xD1B54A32D192ED03ULL);
        for (auto& word : s_) {
            word = splitmix64(state);
        }
    }
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    // Uniform on (0, 1), never 0 or 1.
    double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
    // Standard normal by the Box–Muller transform (one value per call).
    double normal() {
        if (hasSpare_) {
            hasSpare_ = false;
            return spare_;
        }
        const double r = std::sqrt(-2.0 * std::log(uniform()));
        const double phi = 2.0 * 3.141592653589793 * uniform();
        spare_ = r * std::sin(phi);
        hasSpare_ = true;
        return r * std::cos(phi);
    }

  private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
    double spare_ = 0;
    bool hasSpare_ = false;
};

double triangular(double u, double lo, double mode, double hi) {
    const double f = (mode - lo) / (hi - lo);
    return u < f ? lo + std::sqrt(u * (hi - lo) * (mode - lo))
                 : hi - std::sqrt((1 - u) * (hi - lo) * (hi - mode));
}

} // namespace

SampleStorage::SampleStorage(std::size_t count) {
    const std::size_t bytes = std::max<std::size_t>(count, 1) * sizeof(double);
#ifdef __linux__
    constexpr std::size_t kHuge = std::size_t{1} << 21;
    if (bytes >= kHuge) {
        bytes_ = (bytes + kHuge - 1) / kHuge * kHuge;
        void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p != MAP_FAILED) {
            madvise(p, bytes_, MADV_HUGEPAGE);  // advice only: failure is harmless
            data_ = static_cast<double*>(p);
            return;
        }
    }
    bytes_ = 0;
#endif
    heap_.reset(new double[bytes / sizeof(double)]);  // NOLINT(cppcoreguidelines-owning-memory)
    data_ = heap_.get();
}

SampleStorage::~SampleStorage() {
#ifdef __linux__
    if (bytes_ > 0) {
        munmap(data_, bytes_);
    }
#endif
}

// ---- the sampling pass ----------------------------------------------------------

bool Sampler::draw(std::uint64_t b, const std::vector<double*>& columns, std::size_t offset, BlockResult& block,
                   const std::atomic<bool>& exhausted) const {
    const std::size_t nIn = model.inputs.size();
    const std::size_t nOut = model.outputs;
    const auto m = static_cast<Eigen::Index>(normals.size());
    std::vector<double> values(nIn);
    std::vector<double> outputs(nOut);
    Eigen::VectorXd z(m), x(m);
    Generator rng(setup.seed, b);
    block.undefined.assign(nOut, 0);
    block.failed = 0;
    const std::uint64_t first = b * kBlock;
    const std::uint64_t count = std::min(kBlock, setup.samples - first);
    std::uint64_t budget = kMaxRejections + kMeanRejections * count;
    for (std::uint64_t s = 0; s < count && !exhausted.load(std::memory_order_relaxed); ++s) {
        bool drawn = true;
        for (std::size_t i = 0; i < nIn; ++i) {
            const Distribution& d = setup.inputs[i];
            switch (d.kind) {
            case Distribution::Kind::Fixed:
                values[i] = d.a;
                break;
            case Distribution::Kind::Uniform:
                values[i] = d.a + (d.b - d.a) * rng.uniform();
                break;
            case Distribution::Kind::Triangular:
                values[i] = triangular(rng.uniform(), d.a, d.b, d.c);
                break;
            case Distribution::Kind::Normal:
                break; // below, jointly
            }
        }
        if (m > 0) {
            // Truncation by rejection of the whole correlated vector.
            drawn = false;
            for (int attempt = 0; attempt < kMaxRejections && !drawn; ++attempt) {
                if (budget == 0) {
                    return false;
                }
                --budget;
                for (Eigen::Index k = 0; k < m; ++k) {
                    z(k) = rng.normal();
                }
                x.noalias() = lower * z;
                drawn = true;
                for (Eigen::Index k = 0; k < m; ++k) {
                    const std::size_t i = normals[static_cast<std::size_t>(k)];
                    values[i] = setup.inputs[i].a + setup.inputs[i].b * x(k);
                    drawn = drawn && model.inputs[i]->contains(values[i]);
                }
            }
        }
        const std::size_t at = offset + static_cast<std::size_t>(s);
        if (!drawn || !model.evaluate(values, outputs.data())) {
            ++block.failed;
            for (std::size_t o = 0; o < nOut; ++o) {
                ++block.undefined[o];
                columns[o][at] = kNoValue;
            }
            continue;
        }
        for (std::size_t o = 0; o < nOut; ++o) {
            columns[o][at] = outputs[o];
            if (std::isnan(outputs[o])) {
                ++block.undefined[o];
            }
        }
    }
    return true;
}

void RunControl::blockDone() {
    const std::uint64_t d = done.fetch_add(1) + 1;
    if (!progress) {
        return;
    }
    const double total = static_cast<double>(blocks) * passes;
    if (!progress(std::min(1.0, static_cast<double>(d) / total))) {
        cancelled = true;
    }
}

unsigned workerThreads(const MonteCarloSetup& setup, std::uint64_t blocks) {
    const unsigned threads = setup.threads > 0 ? static_cast<unsigned>(setup.threads)
                                               : std::thread::hardware_concurrency();
    return std::clamp(threads, 1U, static_cast<unsigned>(std::min<std::uint64_t>(blocks, 64)));
}

// Draws blocks [first, last) in parallel; block b's samples go to
// columns[o][(b − first)·kBlock + s]. results (when given) gets each block's counts.
void drawBlocks(const Sampler& sampler, std::uint64_t first, std::uint64_t last, const std::vector<double*>& columns,
                std::vector<BlockResult>* results, unsigned threads, RunControl& control) {
    std::atomic<std::uint64_t> next{first};
    onThreads(std::clamp(threads, 1U, static_cast<unsigned>(std::max<std::uint64_t>(last - first, 1))), [&] {
        BlockResult scratch;
        while (!control.stopped()) {
            const std::uint64_t b = next.fetch_add(1);
            if (b >= last) {
                return;
            }
            BlockResult& block = results != nullptr ? (*results)[b] : scratch;
            if (!sampler.draw(b, columns, static_cast<std::size_t>((b - first) * kBlock), block, control.exhausted)) {
                control.exhausted = true;
                return;
            }
            control.blockDone();
        }
    });
}

} // namespace crashspeed::monteCarlo
