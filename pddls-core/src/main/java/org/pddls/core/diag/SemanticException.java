package org.pddls.core.diag;

import java.util.List;

/** Well-formed input that does not make sense: undeclared names, arity or type mismatches, duplicates. */
public class SemanticException extends InputException {
  public SemanticException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }
}
