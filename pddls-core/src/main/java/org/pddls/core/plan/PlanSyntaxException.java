package org.pddls.core.plan;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/** Plan text that is not a sequence of {@code (action arg...)} lines; carries every error's position. */
public class PlanSyntaxException extends InputException {

  public PlanSyntaxException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }
}
