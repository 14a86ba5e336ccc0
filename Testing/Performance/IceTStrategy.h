#pragma once
// IceT, the compositor ParaView ships, behind slic::Strategy so that slic-bench measures it on the
// same pre-rendered images, through the same barriers, against the same serial reference. One
// tile, the sequential strategy, and the single-image strategy named: icet-bswap, icet-radixk,
// icet-radixkr, icet-tree or icet-automatic. IceT talks MPI on its own, so its traffic is what
// it reports (ICET_BYTES_SENT, per rank); messages and bytes into the host are not known.
#include "strategy/Strategy.h"

#include <memory>
#include <string>
#include <vector>

namespace slic::bench
{

// Null when name is not an IceT strategy.
std::unique_ptr<Strategy> createIceTStrategy(const std::string& name, Communicator& communicator);
std::vector<std::string> iceTStrategyNames();

} // namespace slic::bench
