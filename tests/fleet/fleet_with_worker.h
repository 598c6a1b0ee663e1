// FleetWithWorker: the orchestrator's Fleet and robot r1's WorkerNode in this process, over real
// Cyclone DDS on loopback in a domain no other test process uses, the worker serving on a thread
// of its own. A fleet test's fixture derives from it (besides ::testing::Test) and calls
// StartFleetAndWorker in SetUp and StopFleetAndWorker in TearDown.
#pragma once

#include <atomic>
#include <memory>
#include <thread>
#include <utility>

#include <gtest/gtest.h>
#include <tests/support/dds_domain.h>
#include <tests/support/recording_fleet_log.h>

#include <idl/dds_bus.h>
#include <orchestrator/fleet.h>
#include <worker/node/worker_node.h>

namespace gf::testing {

class FleetWithWorker {
 protected:
  ~FleetWithWorker() { StopFleetAndWorker(); }  // in case TearDown did not get to it

  // Starts both, r1 with `robot` (null: simulated), and waits up to 30 s for r1 to join.
  ::testing::AssertionResult StartFleetAndWorker(worker::node::RobotProvider* robot) {
    const idl::DdsOptions dds{ExclusiveDomain(), ""};
    auto bus = idl::DdsBus::Create(dds, idl::WireRole::kOrchestrator, "orchestrator");
    if (!bus.ok()) return ::testing::AssertionFailure() << bus.message();
    orchestrator_bus_ = bus->get();
    auto fleet = orchestrator::Fleet::Create(std::move(bus).value(), log_, core::SystemClock());
    if (!fleet.ok()) return ::testing::AssertionFailure() << fleet.message();
    fleet_ = std::move(fleet).value();
    auto worker_bus = idl::DdsBus::Create(dds, idl::WireRole::kRobot, "r1");
    if (!worker_bus.ok()) return ::testing::AssertionFailure() << worker_bus.message();
    worker_bus_ = worker_bus->get();
    auto node = worker::node::WorkerNode::Create({"r1", robot}, std::move(worker_bus).value(),
                                                 core::SystemClock());
    if (!node.ok()) return ::testing::AssertionFailure() << node.message();
    node_ = std::move(node).value();
    worker_ = std::thread([this] { node_->Run(stop_); });
    if (!fleet_->WaitForWorkers(1, 30.0, stop_))
      return ::testing::AssertionFailure() << "r1 did not join in 30 s";
    return ::testing::AssertionSuccess();
  }

  // Shuts the fleet down, stops the worker and joins its thread; whatever Start got to.
  void StopFleetAndWorker() {
    if (fleet_) fleet_->BeginShutdown();
    stop_ = true;
    if (worker_.joinable()) worker_.join();
    node_.reset();
    fleet_.reset();
  }

  RecordingFleetLog log_;
  std::unique_ptr<orchestrator::Fleet> fleet_;
  std::unique_ptr<worker::node::WorkerNode> node_;
  idl::Bus* orchestrator_bus_ = nullptr;  // owned by fleet_
  idl::Bus* worker_bus_ = nullptr;        // owned by node_
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

}  // namespace gf::testing
