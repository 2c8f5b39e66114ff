package org.pddls.reasoning.owl;

import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/**
 * A reasoning task did not finish within {@link ReasonerSettings#timeout()}: the ontology is too hard for
 * the time allowed. An input problem (the CLI exits with 2), with the task named in the message.
 */
public class ReasoningTimeoutException extends InputException {

  public ReasoningTimeoutException(Diagnostic diagnostic) {
    super(diagnostic);
  }
}
