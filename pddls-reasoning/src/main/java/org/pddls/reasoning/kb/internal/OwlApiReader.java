package org.pddls.reasoning.kb.internal;

import org.pddls.core.diag.Deadline;
import java.io.ByteArrayOutputStream;
import java.util.Map;
import org.apache.jena.graph.Graph;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.riot.system.StreamRDFLib;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.KnowledgeSettings;
import org.semanticweb.owlapi.formats.FunctionalSyntaxDocumentFormat;
import org.semanticweb.owlapi.formats.ManchesterSyntaxDocumentFormat;
import org.semanticweb.owlapi.formats.OWLXMLDocumentFormat;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.io.OWLParserException;
import org.semanticweb.owlapi.io.StreamDocumentSource;
import org.semanticweb.owlapi.io.UnparsableOntologyException;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLDocumentFormat;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyCreationException;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.OWLOntologyStorageException;
import org.xml.sax.SAXParseException;

/**
 * Reads OWL functional syntax, Manchester syntax and OWL/XML with the OWL API (only the parser of the named
 * format is tried, so the error is that parser's), then maps the ontology to triples with the OWL API's own
 * RDF mapping: written as Turtle ({@code @prefix} style) into a buffer and read back by RIOT. Each of the three
 * passes reads or writes through the deadline; the mapping between them does not, which is why {@link
 * KnowledgeLoader} waits for a reading no longer than the deadline.
 */
final class OwlApiReader {

  private final KnowledgeSettings settings;

  private final Deadline deadline;

  OwlApiReader(KnowledgeSettings settings, Deadline deadline) {
    this.settings = settings;
    this.deadline = deadline;
  }

  Graph read(DocumentInput in, KnowledgeFormat format, DiagnosticCollector collector) {
    if (format == KnowledgeFormat.OWL_XML && !XmlSafety.passes(in, collector)) {
      return null;
    }
    OWLOntologyManager manager = OfflineOwlApi.manager();
    OWLOntology ontology;
    try {
      ontology =
          manager.loadOntologyFromOntologyDocument(
              new StreamDocumentSource(
                  DeadlineInput.of(in.content(), deadline), IRI.create(in.base()), owlFormat(format), null),
              OfflineOwlApi.loaderConfiguration(settings.entityExpansionLimit()));
    } catch (OWLOntologyCreationException | RuntimeException e) {
      if (DeadlineInput.isExpiry(e, deadline)) {
        throw DeadlineInput.timedOut(in.name(), deadline);
      }
      // OWLParserException and the OWL API's other runtime exceptions are bad input as well
      collector.report(diagnostic(in.name(), format, e, in.content()));
      return null;
    }
    ByteArrayOutputStream turtle = new ByteArrayOutputStream();
    try {
      manager.saveOntology(ontology, new TurtleDocumentFormat(), DeadlineInput.output(turtle, deadline));
    } catch (OWLOntologyStorageException | RuntimeException e) {
      if (DeadlineInput.isExpiry(e, deadline)) {
        throw DeadlineInput.timedOut(in.name(), deadline);
      }
      collector.report(
          Diagnostic.error(SourceSpan.at(in.name(), 0, 0), "owl-to-rdf",
              "cannot map the ontology to RDF: " + RiotReporter.firstLine(e.getMessage()), ""));
      return null;
    }
    Graph graph = Graphs.newGraph();
    try {
      RDFParser.create()
          .source(DeadlineInput.of(turtle.toByteArray(), deadline))
          .lang(Lang.TURTLE)
          .base(in.base())
          .parse(StreamRDFLib.graph(graph));
    } catch (RuntimeException e) {
      if (DeadlineInput.isExpiry(e, deadline)) {
        throw DeadlineInput.timedOut(in.name(), deadline);
      }
      collector.report(
          Diagnostic.error(SourceSpan.at(in.name(), 0, 0), "owl-to-rdf",
              "the OWL API's RDF mapping of the ontology is unreadable: " + RiotReporter.firstLine(e.getMessage()), ""));
      return null;
    }
    return graph;
  }

  private static OWLDocumentFormat owlFormat(KnowledgeFormat format) {
    return switch (format) {
      case OWL_FUNCTIONAL -> new FunctionalSyntaxDocumentFormat();
      case MANCHESTER -> new ManchesterSyntaxDocumentFormat();
      case OWL_XML -> new OWLXMLDocumentFormat();
      default -> throw new IllegalArgumentException("not an OWL API syntax: " + format);
    };
  }

  /** The parser's own error with its line and column; OWL/XML errors carry them in a SAX exception. */
  static Diagnostic diagnostic(String name, KnowledgeFormat format, Exception e, byte[] content) {
    Throwable cause = e;
    if (e instanceof UnparsableOntologyException u && !u.getExceptions().isEmpty()) {
      Map.Entry<?, OWLParserException> first = u.getExceptions().entrySet().iterator().next();
      cause = first.getValue();
    }
    int line = 0;
    int column = 0;
    String message = null;
    for (Throwable t = cause; t != null; t = t.getCause()) {
      if (t instanceof SAXParseException sax && sax.getLineNumber() > 0) {
        line = sax.getLineNumber();
        column = Math.max(sax.getColumnNumber(), 1);
        message = sax.getMessage();
        break;
      }
      if (t instanceof OWLParserException p && p.getLineNumber() > 0) {
        line = p.getLineNumber();
        column = Math.max(p.getColumnNumber(), 1);
        message = p.getMessage();
      }
      int[] token = JavaCcPositions.of(t);
      if (line == 0 && token != null) {
        line = token[0];
        column = Math.max(token[1], 1);
        message = t.getMessage();
      }
      if (t.getCause() == t) {
        break;
      }
    }
    if (message == null) {
      message = cause.getMessage();
    }
    if (format == KnowledgeFormat.MANCHESTER && line > 1) {
      // the OWL API's Manchester tokenizer counts columns from 0 after the first line (from 1 on it)
      column++;
    }
    // The functional syntax parser ends lines at LF only; the XML parser and Manchester's tokenizer count
    // lone CRs themselves.
    if (format == KnowledgeFormat.OWL_FUNCTIONAL) {
      int[] at = LineEndPositions.remap(content, line, column);
      line = at[0];
      column = at[1];
    }
    return Diagnostic.error(
        SourceSpan.at(name, line, column), "owl-syntax", clean(message), "fix the OWL syntax here");
  }

  /** OWL API messages span many lines (expected-token lists); keep the first lines that say what went wrong. */
  private static String clean(String message) {
    if (message == null || message.isBlank()) {
      return "unparsable ontology";
    }
    String[] lines = message.strip().split("\\R");
    StringBuilder sb = new StringBuilder();
    for (String l : lines) {
      String s = l.strip();
      if (s.isEmpty() || s.startsWith("at ")) {
        continue;
      }
      if (sb.length() > 0) {
        sb.append(' ');
      }
      sb.append(s);
      if (sb.length() > 200) {
        break;
      }
    }
    return sb.length() > 300 ? sb.substring(0, 300) + "..." : sb.toString();
  }
}
