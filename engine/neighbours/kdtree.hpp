#pragma once
// nanoflann (1.4.x API) kd-tree over a snapshot of the positions taken when it is built, so that
// it stays self-consistent while the particles move on (queries then answer for the positions at
// build time; neighbours/candidates.hpp widens and re-filters them). Queries are const and run
// concurrently from the stages. Periodic axes are handled by querying the images of the search
// ball that cross a periodic face.
//
// Particles appended after the build (inlets, outlets) are indexed by a small second tree over
// x[built(), size) at the positions of the last `extend`, so that a handful of new particles does
// not cost a rebuild of the whole tree and of every neighbour list.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/vec.hpp"

namespace rsph {

template <int D>
struct PositionCloud {
    const std::vector<Vec<D>>* x = nullptr;

    std::size_t kdtree_get_point_count() const { return x->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t k) const { return (*x)[i][static_cast<int>(k)]; }
    template <class BBox>
    bool kdtree_get_bbox(BBox&) const { return false; }
};

// nanoflann result set that appends indices straight to the output (no (index, distance) copy).
template <class Index>
struct IndexCollector {
    double radius2;
    std::vector<Index>& out;

    void init() {}
    std::size_t size() const { return out.size(); }
    bool full() const { return true; }
    bool addPoint(double d2, Index i) {
        if (d2 < radius2) out.push_back(i);
        return true;
    }
    double worstDist() const { return radius2; }
};

template <int D>
class KdTree {
public:
    using Index = std::uint32_t;
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<
        nanoflann::L2_Simple_Adaptor<double, PositionCloud<D>>, PositionCloud<D>, D, Index>;

    explicit KdTree(std::size_t leaf_size = 16) : leaf_size_(leaf_size) {}

    // Build over a copy of `x`.
    void build(const std::vector<Vec<D>>& x, const Box<D>& box) {
        points_.resize(x.size());
        parallel_for(x.size(), [&](std::size_t i) { points_[i] = x[i]; });
        cloud_.x = &points_;
        box_ = box;
        tree_ = std::make_unique<Tree>(D, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size_));
        if (!x.empty()) tree_->buildIndex();
        appended_.reset();
    }

    // Index x[built(), x.size()), the particles appended since the build, at their present
    // positions (the built part keeps its snapshot). Call again whenever they moved.
    void extend(const std::vector<Vec<D>>& x) {
        if (x.size() <= built()) {
            appended_.reset();
            return;
        }
        if (!appended_) appended_ = std::make_unique<KdTree>(leaf_size_);
        appended_->build(std::vector<Vec<D>>(x.begin() + static_cast<std::ptrdiff_t>(built()), x.end()), box_);
    }

    std::size_t built() const { return cloud_.x ? cloud_.x->size() : 0; }
    std::size_t size() const { return built() + (appended_ ? appended_->size() : 0); }
    const Box<D>& box() const { return box_; }

    // All indices j with |x_j - q| < radius (minimum image on periodic axes): the built part in
    // the tree's (deterministic) traversal order, or sorted ascending where periodic images were
    // searched, then the appended part likewise.
    void radius_query(const Vec<D>& q, double radius, std::vector<Index>& out) const {
        query_built(q, radius, out);
        if (!appended_) return;
        std::vector<Index> more;
        appended_->radius_query(q, radius, more);
        const Index base = static_cast<Index>(built());
        for (const Index j : more) out.push_back(base + j);
    }

private:
    void query_built(const Vec<D>& q, double radius, std::vector<Index>& out) const {
        out.clear();
        if (built() == 0) return;
        const double r2 = radius * radius;
        const nanoflann::SearchParams params(32, 0.0f, false);
        auto collect = [&](const Vec<D>& centre) {
            IndexCollector<Index> rs{r2, out};
            tree_->radiusSearchCustomCallback(centre.data(), rs, params);
        };
        collect(q);
        bool imaged = false;
        if (box_.any_periodic()) {
            // Images of the query point across each periodic face the ball crosses (all 3^D - 1
            // combinations of shifts where needed).
            std::array<std::array<double, 3>, D> shifts{};
            std::array<int, D> nshift{};
            for (int k = 0; k < D; ++k) {
                nshift[k] = 1;
                shifts[k][0] = 0.0;
                if (!box_.periodic[k]) continue;
                const double L = box_.hi[k] - box_.lo[k];
                if (q[k] - radius < box_.lo[k]) shifts[k][nshift[k]++] = L;
                if (q[k] + radius >= box_.hi[k]) shifts[k][nshift[k]++] = -L;
            }
            std::array<int, D> c{};
            while (true) {
                int k = 0;
                while (k < D && ++c[k] >= nshift[k]) c[k++] = 0;
                if (k == D) break;
                Vec<D> image = q;
                for (int j = 0; j < D; ++j) image[j] += shifts[j][c[j]];
                collect(image);
                imaged = true;
            }
        }
        if (imaged) {
            std::sort(out.begin(), out.end());
            out.erase(std::unique(out.begin(), out.end()), out.end());
        }
    }

    std::size_t leaf_size_;
    std::vector<Vec<D>> points_;  // positions at build time
    PositionCloud<D> cloud_;
    Box<D> box_;
    std::unique_ptr<Tree> tree_;
    std::unique_ptr<KdTree> appended_;  // particles appended since the build
};

}  // namespace rsph
