package org.pddls.core.check;

import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

/**
 * Semantic checks after parsing. Reports every finding of the pass to the handler, then throws a
 * {@link org.pddls.core.diag.SemanticException} if any was an error.
 */
public final class ModelChecker {

  private final CheckSettings settings;

  private ModelChecker(CheckSettings settings) {
    this.settings = settings;
  }

  public static ModelChecker create(CheckSettings settings) {
    return new ModelChecker(settings);
  }

  public void check(Domain domain, ErrorHandler handler) {
    throw new UnsupportedOperationException("in progress");
  }

  public void check(Problem problem, Domain domain, ErrorHandler handler) {
    throw new UnsupportedOperationException("in progress");
  }
}
