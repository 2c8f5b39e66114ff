package org.pddls.cli;

import java.util.LinkedHashMap;
import java.util.Map;
import org.pddls.core.diag.Diagnostic;

/**
 * The libraries' hints name their settings ({@code raise CpSettings.timeout}); a user of the command line
 * needs the option that sets it. Settings without an option are left as they are.
 */
final class LibraryHints {

  private static final Map<String, String> OPTIONS = new LinkedHashMap<>();

  static {
    OPTIONS.put("the reasoner timeout (ReasonerSettings.timeout)", "--timeout");
    OPTIONS.put("CpSettings.timeout", "--timeout");
    OPTIONS.put("ReasonerSettings.timeout", "--timeout");
    OPTIONS.put("CpSettings.maxResults", "--max-rule-results");
    OPTIONS.put("ParserSettings.maxInputBytes", "--max-input-size");
    OPTIONS.put("ContextSettings.maxDocumentBytes", "--max-input-size");
    OPTIONS.put("(--allow-folder DIR; ContextSettings.allowFolder)", "(--allow-folder DIR)");
    OPTIONS.put("ContextSettings.allowFolder", "--allow-folder DIR");
    OPTIONS.put("(pddls: --max-rule-results; library: --max-rule-results)", "(--max-rule-results)");
    OPTIONS.put("the call's deadline (CallDeadline.within)", "--timeout");
  }

  private LibraryHints() {}

  static Diagnostic forCommandLine(Diagnostic d) {
    String hint = d.hint();
    if (hint == null || (hint.indexOf("Settings.") < 0 && hint.indexOf("CallDeadline") < 0)) {
      return d;
    }
    String translated = hint;
    for (Map.Entry<String, String> e : OPTIONS.entrySet()) {
      translated = translated.replace(e.getKey(), e.getValue());
    }
    return translated.equals(hint) ? d
        : new Diagnostic(d.severity(), d.span(), d.code(), d.message(), translated);
  }
}
