// Many robots behind one DDS participant: a computer that speaks for several robots (a gateway to
// a cell of robots, or a load generator playing hundreds). Each robot keeps what binds it on the
// wire: its own writers in its own partition ("robots/ID", idl/wire_roles.h), its own sequence
// numbers, its own announcement (whose liveliness the participant asserts for all of them), and
// it retires its own requests; destroying its bus deletes its writers, so it leaves alone. What
// they share is the participant and its readers: one reader per topic the orchestrator writes
// (jobs, cancellations, answers) instead of one per robot, held by a bus of the group's own
// ("group-of-" the first robot's id, whose writers write nothing), handing each sample to the
// robot it names (its robot id). So the orchestrator sends each of those samples to one reader per
// group, not one per robot, and discovery has one participant per group.
//
// What differs from one participant per robot: the group lives and dies together (a crash of the
// process loses every robot in it, each noticed by its announcement), and with DDS Security the
// participant's permissions must grant every robot's partition. Robots read only the topics the
// orchestrator writes (a group member's Subscribe to another topic is refused with an error
// logged); stats() are the shared readers'.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <core/status.h>
#include <idl/bus.h>
#include <idl/dds_bus.h>

namespace gf::idl {

// One bus per id in `robot_ids` (1 or more valid robot ids, no repeats), all on one new
// participant, started: each member's Start() does nothing more, and its handlers may be set
// before or after. Members may be destroyed in any order; the participant goes with the last.
core::Result<std::vector<std::unique_ptr<Bus>>> CreateRobotGroup(
    const DdsOptions& options, const std::vector<std::string>& robot_ids);

}  // namespace gf::idl
