package org.pddls.jena.json;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/** Bad PDDL-JSON or PDDL-JSON-LD: malformed JSON, unknown keys, wrong shapes; located where JSON allows. */
public class PddlJsonException extends InputException {
  public PddlJsonException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }
}
