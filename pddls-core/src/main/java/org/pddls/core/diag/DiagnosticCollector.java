package org.pddls.core.diag;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;

/**
 * Collects diagnostics in the order reported and forwards them to a downstream handler. Every stage of the
 * library reports through one of these so that it can tell, at the end of its pass, whether to throw.
 */
public final class DiagnosticCollector implements ErrorHandler {

  private final ErrorHandler downstream;
  private final int maxErrors;
  private final Function<List<Diagnostic>, ? extends InputException> failure;
  private final List<Diagnostic> diagnostics = new ArrayList<>();
  private int errors;

  /**
   * @param maxErrors after this many errors the stage gives up with a fatal "too many errors", as compilers
   *     do, so that garbage input costs bounded output
   * @param failure makes the exception this stage throws (e.g. {@code SyntaxException::new})
   */
  public DiagnosticCollector(
      ErrorHandler downstream,
      int maxErrors,
      Function<List<Diagnostic>, ? extends InputException> failure) {
    this.downstream = downstream == null ? ErrorHandler.silent() : downstream;
    this.maxErrors = maxErrors;
    this.failure = failure;
  }

  public DiagnosticCollector(ErrorHandler downstream) {
    this(downstream, 100, InputException::new);
  }

  @Override
  public void report(Diagnostic diagnostic) {
    diagnostics.add(diagnostic);
    downstream.report(diagnostic);
    if (diagnostic.severity() == Severity.FATAL) {
      throw failure.apply(diagnostics);
    }
    if (diagnostic.severity() == Severity.ERROR && ++errors >= maxErrors) {
      Diagnostic stop =
          Diagnostic.fatal(
              diagnostic.span(),
              "too-many-errors",
              "too many errors (" + errors + "), giving up",
              "fix the errors above first");
      diagnostics.add(stop);
      downstream.report(stop);
      throw failure.apply(diagnostics);
    }
  }

  public boolean hasErrors() {
    return errors > 0;
  }

  public int errorCount() {
    return errors;
  }

  public List<Diagnostic> diagnostics() {
    return List.copyOf(diagnostics);
  }

  /** Ends a pass: throws an {@link InputException} with everything found if any error was reported. */
  public void throwIfErrors() {
    if (errors > 0) {
      throw failure.apply(diagnostics);
    }
  }
}
