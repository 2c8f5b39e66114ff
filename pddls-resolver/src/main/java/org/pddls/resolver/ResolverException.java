package org.pddls.resolver;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/**
 * The inputs cannot be resolved: conflicting definitions across domains, a problem whose {@code :domain} is
 * none of the domains, an init fact or object type the knowledge contradicts. Carries every error found.
 */
public class ResolverException extends InputException {

  public ResolverException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }

  public ResolverException(Diagnostic diagnostic) {
    super(diagnostic);
  }
}
