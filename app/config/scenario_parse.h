// Inside the scenario loader (app/config/scenario*.cc, motion_parse.cc, overrides.cc): the pieces the tables call.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "app/config/scenario.h"
#include "app/config/schema.h"
#include "app/config/yaml_check.h"

namespace imubench {

// The whole tree, every section through its table (scenario_tables.cc).
void parseRoot(const Ctx& c, const YAML::Node& root, Scenario& s);
void emitRoot(YAML::Emitter& e, const Scenario& s);

// The sections' tables: chip and firmware (scenario_tables_firmware.cc), estimators and outputs
// (scenario_tables_outputs.cc); the rows of a firmware.press item and of outputs.video (for the schema's table in docs/scenario-reference.md).
Field<Scenario> chipSection();
Field<Scenario> firmwareSection();
Field<Scenario> estimatorsRow();
Field<Scenario> outputsSection();
const std::vector<Field<Scenario::Press>>& pressRows();
const std::vector<Field<Scenario::Video>>& videoRows();

// setup: and motion: (motion_parse.cc): joints and their units against the setup, locks, the servos' speed limits.
void parseSetup(const Ctx& c, const YAML::Node& n, const std::string& path, Scenario& s);
void emitSetup(YAML::Emitter& e, const Scenario& s);
void parseMotion(const Ctx& c, const YAML::Node& n, const std::string& path, Scenario& s);
void emitMotion(YAML::Emitter& e, const Scenario& s);
// The keys of a `hand:` segment ({ hand: { rate_rms_dps: 60, ... }, for_s: S }, app/config/hand_motion.h).
const std::vector<Field<HandMotionSpec>>& handRows();

// Whether the reference types key `path` (list indices as numbers) as text: --set takes such a value as written.
bool schemaKeyIsText(const std::string& path);

// --set and --estimators, applied to the tree before it is checked (overrides.cc).
void applySet(YAML::Node root, const std::string& arg, Ctx& c);
void estimatorsAsMap(YAML::Node root);
void selectEstimators(YAML::Node root, const std::string& list, Ctx& c);
// Refuses a key given twice on the command line, and a --set of an estimator --estimators leaves out.
void checkCommandLine(const Ctx& c);

}  // namespace imubench
