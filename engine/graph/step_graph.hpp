#pragma once
// One time step as a oneTBB flow graph:
//
//   neighbours -> density -> pairs -+-> timestep --+-> pair_forces -> integrate -> boundaries
//                                   +-> gradients -+
//
// density includes the wall ghosts' mirrored states (boundary/wall_states.hpp). timestep and
// gradients depend only on the completed lists and run side by side; pair_forces
// waits for both (RSPH samples at the step's dt, GSPH order 2 needs the gradients). Inside each node the
// stage runs its own parallel loop. neighbours and density are skipped when the state is already
// prepared (after an output).
#include <tbb/flow_graph.h>

#include "graph/step_context.hpp"

namespace rsph {

template <class Context>
class StepGraph {
public:
    explicit StepGraph(Context& ctx)
        : ctx_(ctx),
          neighbours_(g_, [this](const msg&) { if (!ctx_.prepared) ctx_.stage_neighbours(); }),
          density_(g_, [this](const msg&) { if (!ctx_.prepared) ctx_.stage_density(); }),
          pairs_(g_, [this](const msg&) { ctx_.stage_pairs(); }),
          timestep_(g_, [this](const msg&) { ctx_.stage_timestep(); }),
          gradients_(g_, [this](const msg&) { ctx_.stage_gradients(); }),
          pair_forces_(g_, [this](const msg&) { ctx_.stage_pair_forces(); }),
          integrate_(g_, [this](const msg&) { ctx_.stage_integrate(); }),
          boundaries_(g_, [this](const msg&) { ctx_.stage_boundaries(); }) {
        using tbb::flow::make_edge;
        make_edge(neighbours_, density_);
        make_edge(density_, pairs_);
        make_edge(pairs_, timestep_);
        make_edge(pairs_, gradients_);
        make_edge(timestep_, pair_forces_);
        make_edge(gradients_, pair_forces_);
        make_edge(pair_forces_, integrate_);
        make_edge(integrate_, boundaries_);
    }

    StepGraph(const StepGraph&) = delete;
    StepGraph& operator=(const StepGraph&) = delete;

    void run_step() {
        neighbours_.try_put(msg());
        g_.wait_for_all();
    }

private:
    using msg = tbb::flow::continue_msg;
    using node = tbb::flow::continue_node<msg>;

    Context& ctx_;
    tbb::flow::graph g_;
    node neighbours_, density_, pairs_, timestep_, gradients_, pair_forces_, integrate_, boundaries_;
};

}  // namespace rsph
