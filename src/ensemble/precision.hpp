#pragma once
// How many replicas a condition gets. Without a precision target: the study's packings. With
// one: the two-stage (Stein) rule on the pilots' ln N_L, in canonical order, so the count
// depends on the pilots' results only, never on arrival order or rank count. Censored pilots
// enter through the censored log-normal MLE's sigma; with fewer than two liquefied pilots no
// spread can be estimated and the condition stays at its pilots ("N_L > limit" or nearly).
#include <vector>

#include "ensemble/plan.hpp"
#include "lab/replica.hpp"

namespace liq::ensemble {

long replicas_for(const StudyPlan& plan, const std::vector<lab::ReplicaResult>& pilots);

}  // namespace liq::ensemble
