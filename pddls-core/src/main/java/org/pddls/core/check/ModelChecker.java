package org.pddls.core.check;

import org.pddls.core.check.internal.DomainChecker;
import org.pddls.core.check.internal.ProblemChecker;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.SemanticException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

/**
 * Semantic checks after parsing: undeclared or duplicate symbols, arities, argument types, features used
 * without their requirement. Reports every finding of the pass to the handler, then throws a
 * {@link SemanticException} if any was an error. Under {@link CheckSettings#LENIENT} the well-known quirks
 * of published benchmarks are warnings; under {@link CheckSettings#STRICT} they are errors. Thread-safe:
 * a checker holds only its settings; the work is linear in the size of the model.
 */
public final class ModelChecker {

  private final CheckSettings settings;

  private ModelChecker(CheckSettings settings) {
    this.settings = settings;
  }

  public static ModelChecker create(CheckSettings settings) {
    return new ModelChecker(settings);
  }

  public CheckSettings settings() {
    return settings;
  }

  /** @throws SemanticException after the pass, if an error was found */
  public void check(Domain domain, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    DomainChecker.check(domain, collector, settings.strict());
    collector.throwIfErrors();
  }

  /** Checks a problem against its domain (the domain itself is assumed checked). */
  public void check(Problem problem, Domain domain, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    ProblemChecker.check(problem, domain, collector, settings.strict());
    collector.throwIfErrors();
  }

  private DiagnosticCollector collector(ErrorHandler handler) {
    return new DiagnosticCollector(handler, settings.maxErrors(), SemanticException::new);
  }
}
