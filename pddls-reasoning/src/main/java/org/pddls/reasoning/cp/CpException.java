package org.pddls.reasoning.cp;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/**
 * A conditional-predicate rule that cannot be evaluated: a SPARQL syntax error (line and column in the
 * query), a refused form (UPDATE, DESCRIBE, SERVICE, script functions), a wrong arity, a time-out or a
 * result cap exceeded. Every rule is tried before this is thrown, so it carries all the errors.
 */
public class CpException extends InputException {
  public CpException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }
}
