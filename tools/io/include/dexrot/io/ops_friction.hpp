// ops_friction.hpp - the oracle's Coulomb contacts (SPEC 2e): the optional
// per-contact "mu" of `force_closure` and the op `critical_friction`.
//
// force_closure: a contact may carry "mu" (a rational >= 0; default 0). When no
//   contact has a positive mu the answer is today's frictionless one, byte for
//   byte. Otherwise the out fields are computed on the cone-edge wrenches:
//   wrenches (each contact's normal wrench, as today), cone_wrenches (per
//   contact its edge wrenches: [w(n + mu n_perp), w(n - mu n_perp)], or [w(n)]
//   when its mu is 0), rank, force_closure and unresisted (when not force
//   closure) of all the edge wrenches; at most io::max_contacts edge wrenches
//   (a contact with mu > 0 has two), else too_large.
// critical_friction: in contacts (at most max_friction_contacts, no "mu": they
//   share the one mu searched for), polygon (for edge contacts), optional width
//   (a positive rational: the isolating interval is refined to at most that).
//   out: kind ("none" | "rational" | "algebraic"), and unless none:
//   mu_star (rational), or polynomial (integer coefficients, constant term
//   first) and interval [lo, hi] (exactly one root of the polynomial in the
//   open interval, and it is mu*); force_closure_at_mu_star; candidates (the
//   distinct positive roots of the determinant polynomials below upper);
//   upper (a rational above every candidate).
// Errors: parse (a mu that is not a rational, or negative; a mu in
//   critical_friction's contacts; a bad width), degenerate (a zero push, with
//   or without mu: its cone is undefined), too_large, and those of the contacts.
// Definitions: core/include/dexrot/friction.hpp.
#pragma once

#include "dexrot/friction.hpp"
#include "dexrot/io/oracle.hpp"

#include <cstddef>

namespace dexrot::io {

/// critical_friction examines every triple of 2k edge wrenches with exact
/// polynomial algebra: at most 8 contacts, and rationals (as strings, in its
/// contacts and polygon) of at most 40 characters, else too_large. Worst case
/// measured: about 1 s (mpq) and 12 s (cpp) for 8 raw contacts.
inline constexpr std::size_t max_friction_contacts = 8;
inline constexpr std::size_t max_friction_rational_chars = 40;

/// The force_closure handler: `frictionless` when no contact has a positive
/// mu (mu fields validated first), the frictional test otherwise.
Handler force_closure_with_friction(Handler frictionless);

/// The handler of `critical_friction` (both backends).
Handler critical_friction_handler();

/// critical_friction's answer fields for a computed mu* (as the op prints them;
/// the claim checks record the same in their witnesses).
template <class FT>
nlohmann::json to_json(const CriticalFriction<FT>& r);

}  // namespace dexrot::io
