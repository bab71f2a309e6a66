#include "coupling/contacts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "coupling/contact_potential.hpp"
#include "fem/rigid_body.hpp"

namespace bastion {

template <int D>
void add_contacts(const Params& root, Simulation<D>& sim, FeBody<D>* fe) {
  for (const auto& tp : root.tables("contacts")) {
    const Params& t = *tp;
    typename ContactPotential<D>::Options o;
    o.sph_body = t.string("sph_body");
    o.body = t.string("body");
    if (t.has("stiffness")) o.stiffness = t.positive("stiffness");
    o.stiffness_factor = t.number_in("stiffness_factor", 1.0, 1e-6, 1e6);
    o.exponent = t.number_in("exponent", 4.0, 2.0, 16.0);
    o.average_smoothing = t.choice("smoothing", "average", {"particle", "average"}) == "average";
    o.offset = t.number_in("offset", 0.5, 0.0, 2.0);
    o.where = t.loc();
    if constexpr (D == 1) t.fail("body", "contacts need dimension = 2 or 3");
    if (!sim.sph) t.fail("sph_body", fmt::format("found \"{}\", but the run has no [[bodies]] (SPH)", o.sph_body));
    const auto& names = sim.sph->body_names();
    if (std::find(names.begin(), names.end(), o.sph_body) == names.end())
      t.fail("sph_body", fmt::format("found \"{}\", expected an SPH body defined under [[bodies]]", o.sph_body));
    FeNodes<D>* nodes = nullptr;
    std::vector<int> ids;
    bool node_dt = false;
    for (auto& b : sim.other_bodies) {
      auto* rb = dynamic_cast<RigidBody<D>*>(b.get());
      if (rb && rb->name() == o.body) {
        nodes = &rb->nodes;
        for (size_t n = 0; n < rb->nodes.size(); ++n) ids.push_back(static_cast<int>(n));
        break;
      }
    }
    if (!nodes && fe && fe->part_index(o.body) >= 0) {
      if (sim.axisymmetric)
        t.fail("body", fmt::format("found FE part \"{}\": in axisymmetric runs a contact takes a [[rigid_bodies]] body (of revolution) only", o.body));
      const int part = fe->part_index(o.body);
      nodes = &fe->nodes;
      node_dt = true;
      std::vector<char> used(fe->nodes.size(), 0);
      for (const auto& b : fe->blocks)
        if (b.part == part)
          for (int n : b.conn) used[n] = 1;
      for (size_t n = 0; n < used.size(); ++n)
        if (used[n]) ids.push_back(static_cast<int>(n));
    }
    if (!nodes)
      t.fail("body", fmt::format("found \"{}\", expected a [[rigid_bodies]] name or an FE [[parts]] name", o.body));
    if (ids.empty()) t.fail("body", fmt::format("body \"{}\" has no nodes to contact", o.body));
    sim.interactions.push_back(std::make_unique<ContactPotential<D>>(o, *nodes, std::move(ids), node_dt));
  }
}

template void add_contacts<1>(const Params&, Simulation<1>&, FeBody<1>*);
template void add_contacts<2>(const Params&, Simulation<2>&, FeBody<2>*);
template void add_contacts<3>(const Params&, Simulation<3>&, FeBody<3>*);

}  // namespace bastion
