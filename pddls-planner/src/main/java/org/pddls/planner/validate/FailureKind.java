package org.pddls.planner.validate;

/** Why a plan is invalid. */
public enum FailureKind {
  /** A step names an action the domain does not define. */
  UNKNOWN_ACTION,
  /** A step gives more or fewer arguments than the action has parameters. */
  WRONG_ARITY,
  /** A step's argument is neither an object of the problem nor a constant of the domain. */
  UNKNOWN_OBJECT,
  /** A step's argument is not of its parameter's type. */
  WRONG_TYPE,
  /** A step's precondition is false in the state it is applied in. */
  PRECONDITION_FALSE,
  /** A numeric fluent without a value was read (in a condition, an effect or the goal). */
  UNDEFINED_VALUE,
  /** Arithmetic without a result: division by zero. */
  ARITHMETIC_ERROR,
  /** One step assigns two different values to the same numeric fluent. */
  CONFLICTING_EFFECTS,
  /** Every step applies, but the goal is false in the final state. */
  GOAL_NOT_SATISFIED
}
