package org.pddls.reasoning.cp.internal;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.Severity;

/**
 * Forwards diagnostics to the caller's handler and keeps them, so that a stage can finish its pass and then
 * throw with every error, and return its warnings in its result.
 */
public final class StageDiagnostics implements ErrorHandler {

  private final ErrorHandler downstream;
  private final List<Diagnostic> all = new ArrayList<>();
  private RuleSite where = RuleSite.NONE;

  public StageDiagnostics(ErrorHandler downstream) {
    this.downstream = downstream == null ? ErrorHandler.silent() : downstream;
  }

  @Override
  public void report(Diagnostic diagnostic) {
    all.add(diagnostic);
    downstream.report(diagnostic);
  }

  /** Where the next {@link #warning} and {@link #error} are placed: the rule being evaluated. */
  void at(RuleSite site) {
    this.where = site == null ? RuleSite.NONE : site;
  }

  public void warning(String code, String message, String hint) {
    report(Diagnostic.warning(where.span(), code, message, hint));
  }

  public void error(String code, String message, String hint) {
    report(Diagnostic.error(where.span(), code, message, hint));
  }

  /** An error at a position in the text of the rule being evaluated (line and column from 1). */
  void errorInside(int line, int column, String code, String message, String hint) {
    report(Diagnostic.error(where.inside(line, column), code, message, hint));
  }

  public List<Diagnostic> warnings() {
    return all.stream().filter(d -> d.severity() == Severity.WARNING).toList();
  }

  public boolean hasErrors() {
    return all.stream().anyMatch(d -> d.severity() != Severity.WARNING);
  }

  public List<Diagnostic> diagnostics() {
    return List.copyOf(all);
  }
}
