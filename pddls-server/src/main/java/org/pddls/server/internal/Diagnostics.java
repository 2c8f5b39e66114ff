package org.pddls.server.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObjectBuilder;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.diag.Severity;

/**
 * Collects what the libraries report during one request, and writes diagnostics as data: the source is the
 * name each input was read under ({@code problem}, {@code domains[0]}, {@code knowledge[1]}).
 */
final class Diagnostics implements ErrorHandler {

  private final List<Diagnostic> all = new ArrayList<>();

  @Override
  public synchronized void report(Diagnostic d) {
    if (!all.contains(d)) {
      all.add(d);
    }
  }

  /** The exception's diagnostics not yet reported, then every error. */
  synchronized List<Diagnostic> with(InputException e) {
    e.diagnostics().forEach(this::report);
    if (e.diagnostics().isEmpty()) {
      report(Diagnostic.error(null, "invalid-input", String.valueOf(e.getMessage()), ""));
    }
    return errors();
  }

  synchronized List<Diagnostic> errors() {
    return all.stream().filter(d -> d.severity() != Severity.WARNING).toList();
  }

  synchronized List<Diagnostic> warnings() {
    return all.stream().filter(d -> d.severity() == Severity.WARNING).toList();
  }

  synchronized boolean hasErrors() {
    return !errors().isEmpty();
  }

  static JsonArray toJson(List<Diagnostic> diagnostics) {
    JsonArrayBuilder a = Jsons.array();
    for (Diagnostic d : diagnostics) {
      JsonObjectBuilder o = Jsons.object()
          .add("source", d.span().file().isEmpty() ? "request" : d.span().file())
          .add("line", d.span().line())
          .add("column", d.span().column())
          .add("severity", d.severity() == Severity.WARNING ? "warning" : "error")
          .add("code", d.code())
          .add("message", d.message());
      if (!d.hint().isEmpty()) {
        o.add("hint", d.hint());
      }
      a.add(o);
    }
    return a.build();
  }
}
