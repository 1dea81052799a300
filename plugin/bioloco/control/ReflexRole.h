#pragma once
/** @file
 * The paper's eight MTU roles per leg (Wang et al. 2012 §3; Geyer & Herr 2010's seven plus RF from Song & Geyer
 * 2015). The reflex laws of §4.2–4.3 address a leg's MTUs by these roles; ReflexControllerWiring resolves each
 * role once, at wiring time, to the leg's MTU whose muscle-set name is the role's symbol (SOL, TA, ...).
 */
namespace bioloco {

/** A role in the paper's reflex laws, in the order of the paper's stance-law table (§4.2). */
enum class ReflexRole { SOL = 0, TA, GAS, VAS, HAM, RF, GLU, HFL };
constexpr int kNumReflexRoles = 8;

/** The role's symbol ("SOL", ...): also the muscle-set name of the MTU type that fills it. */
const char* toString(ReflexRole role);
/** All roles, in enum order. */
constexpr ReflexRole kReflexRoles[kNumReflexRoles] = {ReflexRole::SOL, ReflexRole::TA,  ReflexRole::GAS,
                                                      ReflexRole::VAS, ReflexRole::HAM, ReflexRole::RF,
                                                      ReflexRole::GLU, ReflexRole::HFL};

}  // namespace bioloco
