package org.pddls.planner.validate.internal;

import java.util.List;
import org.pddls.planner.validate.FailureKind;

/**
 * Evaluation cannot go on: an undefined fluent was read, a division by zero, two assignments of one
 * fluent. Caught by the step that was being applied and turned into its failure, never thrown out of
 * the validator.
 */
final class EvaluationException extends RuntimeException {
  private final FailureKind kind;
  private final List<String> literals;

  EvaluationException(FailureKind kind, List<String> literals, String message) {
    super(message, null, false, false);
    this.kind = kind;
    this.literals = List.copyOf(literals);
  }

  FailureKind kind() {
    return kind;
  }

  List<String> literals() {
    return literals;
  }
}
