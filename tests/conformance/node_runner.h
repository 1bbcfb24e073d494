#pragma once
// Runs one of the Node scripts in tests/conformance (three.js r187 from npm) on a JSON
// request and returns its JSON response: `node <script> request.json response.json`.
// Node and node_modules are requirements of the test suite (`make test` installs them
// with npm ci), so when either is missing this throws with the fix in the message and
// the test fails; it never skips.
#include <nlohmann/json.hpp>

#include <string>

namespace kinema::conformance {

// `script` is a file name relative to tests/conformance (e.g. "three_math.mjs"). Throws
// std::runtime_error naming node's stderr, the exit status and the kept request file.
nlohmann::json runThree(const std::string& script, const nlohmann::json& request);

}  // namespace kinema::conformance
