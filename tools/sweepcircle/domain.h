// SPDX-License-Identifier: MIT
// What the commands that triangulate a .poly share (poly_command.cpp); their quality options
// are in quality.h.
#pragma once

#include <string>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/io/poly.h>

namespace sweepcircle {
namespace cli {

/// The segments of a .poly as the library takes them (endpoints 0-based, file order).
std::vector<Segment> segments_of(const io::PolyFile& f);
/// The domain of a .poly under `rule`: its hole seeds and regions (seed, attribute, maximum area).
ConstrainedOptions domain_of(const io::PolyFile& f, DomainRule rule);

/// triangulate_constrained() on the contents of a .poly (or .node) named `name` in messages.
/// A segment or point problem is printed as "sweepcircle: FILE: segment I: ...", numbered as
/// in the file, and false returned.
bool triangulate_domain(const io::PolyFile& f, const std::vector<Segment>& segments, const ConstrainedOptions& options,
                        const std::string& name, ConstrainedTriangulation& t);

}  // namespace cli
}  // namespace sweepcircle
