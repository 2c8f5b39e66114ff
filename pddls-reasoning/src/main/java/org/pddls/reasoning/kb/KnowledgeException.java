package org.pddls.reasoning.kb;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/**
 * Knowledge that cannot be loaded: a syntax error (file, line, column), an unreadable file, an import that
 * no catalog entry or allowed prefix resolves, an XML document that declares external entities or expands
 * too many. Carries every diagnostic found in the pass.
 */
public class KnowledgeException extends InputException {

  public KnowledgeException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }

  public KnowledgeException(Diagnostic diagnostic) {
    super(diagnostic);
  }
}
