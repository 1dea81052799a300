#pragma once
/** @file
 * The text of docs/controller_parameters.md, generated from ReflexControllerParameterTable: one table per block of
 * a controller file, one row per key (key, paper symbol, unit, range, default, source, meaning).
 * tests/control/test_reflex_controller_parameters.cpp fails when the committed file differs; regenerate with
 *   BIOLOCO_DOCS_WRITE=1 ./build/tests/bioloco_tests --gtest_filter='ControllerParameterDocs.*'
 */
#include <string>

namespace bioloco {

/** The Markdown text of docs/controller_parameters.md. */
std::string controllerParametersMarkdown();

}  // namespace bioloco
