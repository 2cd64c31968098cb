// builders.hpp - one builder per op (grouped as tools/io/ops_*.cpp): each
// computes the query's geometry with the core templates the oracle runs and
// fills a Picture. The query has already been answered by the oracle without
// error (draw.cpp), so its fields are valid; `answer` is that answer.
#pragma once

#include "scene.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace dexrot::tool::drawing {

using nlohmann::json;

/// motion / track: Lemma 1 (and Lemma 2) at pose t (ops_motion.cpp).
Picture draw_motion(const json& q, bool track);
/// reach: the first event of the tracking motion (SPEC 3) (ops_blocking.cpp).
Picture draw_reach(const json& q);
/// regions: Definitions 1 and 2 (ops_blocking.cpp).
Picture draw_regions(const json& q);
/// decide: the theorem's decision (Lemma 5 link graph) (ops_blocking.cpp).
Picture draw_decide(const json& q);
/// containing_triangles: section 2.3 (ops_containing.cpp).
Picture draw_containing(const json& q);
/// force_closure: contacts, pushes and friction cones (ops_friction.cpp).
Picture draw_force_closure(const json& q);
/// gait: the blocked configuration of each step, in the body frame (ops_gait.cpp).
Picture draw_gait(const json& q, const json& answer);
/// robust: the survival sets W on the middle edges (ops_robust.cpp).
Picture draw_robust(const json& q, const json& answer);

/// A corpus entry whose failure is that the oracle refuses its input (with
/// `code` and `message`): the polygon, the contacts, G and M, and the refusal
/// (ops_refused.cpp). Throws what reading the polygon throws.
Picture draw_refused(const json& q, const std::string& code, const std::string& message);

}  // namespace dexrot::tool::drawing
