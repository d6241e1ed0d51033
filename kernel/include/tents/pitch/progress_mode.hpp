#pragma once
// How the pitcher bounds each apex beyond causality: the progress rules it can run.
//
// paper          Üngör and Sheffer: the largest causal double, nothing else. Progress is
//                proved on acute meshes only (Lemma 1); on others the front can stall.
// box            the element-box rule (docs/progress-rules.md): per space simplex T a box
//                of time differences kappa_{i,T} inside which every front simplex is
//                causal; a vertex rises to at most min over T and the other vertices y of T
//                of tau(y) + kappa_{v,T}. Proved to reach T on any valid simplicial mesh in
//                any dimension, with an a-priori bound on the number of tents.
// hybrid         boxes on the elements that are not acute (or whose cones are anisotropic),
//                the paper's cone-only rule on acute ones: taller tents, progress proved
//                the same way (docs/progress-rules.md).
// erickson       Erickson, Guoy, Sullivan and Üngör (2005): at each simplex T of the star,
//                tau'(p) <= max over the other vertices of tau + (1 - eps) h_T(p), h_T(p)
//                the cone height of p over its opposite facet.
// ngstents_edge  ngstents' "edge" rule with its local factor: tau'(v) <= min over neighbours
//                u of tau(u) + ct(e) |e| / c_e (ct(e) |e| ngstents' local length of e).
// ngstents_vol   ngstents' "vol" rule: each element's cone root scaled by its local
//                factor; bases with too little room wait (readiness).
// Every apex of every mode is the largest double at or below the rule's bound that the
// exact predicates confirm causal: no mode needs a safety factor.

#include <optional>
#include <string>

namespace tents {

enum class ProgressMode { paper, box, hybrid, erickson, ngstents_edge, ngstents_vol };

// "paper", "box", "hybrid", "erickson", "ngstents-edge", "ngstents-vol".
std::optional<ProgressMode> progress_mode_from_name(const std::string& name);
const char* progress_mode_name(ProgressMode mode);

}  // namespace tents
