// Exact serialisation of a protocol::Packing for the store and for MPI messages.
// The geometry is a BLOB of raw IEEE-754 doubles (bit-exact, so shear() from a packing read back
// equals shear() from the in-memory one); the preparation StageResult travels as JSON, whose
// doubles nlohmann_json writes in shortest round-trip form (also exact).
#pragma once
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/protocol/trial.hpp"

namespace ys::campaign {

std::vector<std::uint8_t> encode_packing(const protocol::Packing& k);
// Throws std::runtime_error on a truncated or foreign blob.
protocol::Packing decode_packing(const std::vector<std::uint8_t>& blob, const nlohmann::json& prep);

// The inverse of protocol::to_json(StageResult); null (a non-finite residual) reads as NaN.
protocol::StageResult stage_from_json(const nlohmann::json& j);

}  // namespace ys::campaign
