package org.pddls.core.diag;

import java.util.List;

/** The input is not well-formed PDDL (or PDDLS): lexical or grammatical errors, bad encoding, too deep. */
public class SyntaxException extends InputException {
  public SyntaxException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }
}
