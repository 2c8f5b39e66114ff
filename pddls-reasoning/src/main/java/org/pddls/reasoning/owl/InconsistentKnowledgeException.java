package org.pddls.reasoning.owl;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/**
 * The knowledge (with a problem's facts, if any) has no model. The first diagnostic says so; the following
 * ones list a minimal set of axioms responsible (a justification), each with the document that asserts it
 * when known. The CLI exits with 2.
 */
public class InconsistentKnowledgeException extends InputException {

  private final List<String> justification;

  public InconsistentKnowledgeException(List<Diagnostic> diagnostics, List<String> justification) {
    super(diagnostics);
    this.justification = List.copyOf(justification);
  }

  /** The responsible axioms in Manchester-like syntax, empty when no explanation was found in time. */
  public List<String> justification() {
    return justification;
  }
}
