package org.pddls.jena.context;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/**
 * A {@code :context} that cannot be given a JSON-LD meaning: an undefined prefix, an invalid IRI, a term
 * defined twice with different IRIs, a cyclic or unreachable context reference, a context document that is
 * not a JSON-LD context. Carries every diagnostic found in the pass.
 */
public class ContextException extends InputException {

  public ContextException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }

  public ContextException(Diagnostic diagnostic) {
    super(diagnostic);
  }
}
