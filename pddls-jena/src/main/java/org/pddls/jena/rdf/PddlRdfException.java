package org.pddls.jena.rdf;

import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;

/** Bad RDF or JSON-LD input: a syntax error (located where the parser says), or a graph that is not a PDDL document. */
public class PddlRdfException extends InputException {
  public PddlRdfException(List<Diagnostic> diagnostics) {
    super(diagnostics);
  }
}
