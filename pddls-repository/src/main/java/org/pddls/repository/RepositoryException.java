package org.pddls.repository;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;

/**
 * A repository that cannot be used as asked: a TDB2 folder another process holds, an endpoint that is down,
 * slow or refuses the credentials, an update given to {@code query}. Bad input (exit 2 in the CLI): the
 * diagnostic names the repository (never its credentials), a stable code and what to do.
 */
public class RepositoryException extends InputException {

  public RepositoryException(String location, String code, String message, String hint) {
    super(Diagnostic.error(new SourceSpan(location, 0, 0, 0, 0), code, message, hint));
  }

  public RepositoryException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }

  /** The stable code of the first error, e.g. {@code repo-locked}. */
  public String code() {
    return errors().isEmpty() ? "repo-error" : errors().get(0).code();
  }
}
