package org.pddls.core.diag;

/**
 * Where diagnostics go, as in Jena RIOT's error handler: the library reports, the caller decides what a
 * warning or an error means for it (print, log, collect, throw). After an {@link Severity#ERROR} the
 * reporting stage goes on to find every error of the pass, then throws an {@link InputException}; after a
 * {@link Severity#FATAL} it throws at once.
 */
@FunctionalInterface
public interface ErrorHandler {

  void report(Diagnostic diagnostic);

  /** Drops everything: the stage still throws on errors. */
  static ErrorHandler silent() {
    return d -> {};
  }
}
