package org.pddls.reasoning.kb.internal;

import org.apache.jena.graph.Graph;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.pddls.core.diag.Deadline;
import org.apache.jena.riot.system.StreamRDFLib;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.ContextResolver;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.KnowledgeSettings;

/**
 * Reads the RDF syntaxes with Jena RIOT. JSON-LD goes through the deny-by-default document loader of
 * pddls-jena's {@link ContextResolver}; RDF/XML passes {@link XmlGuard} first and Jena's StAX input runs
 * with external entities off and the JDK's entity expansion limit.
 */
final class RdfReader {

  private final KnowledgeSettings settings;
  private final ContextResolver jsonLd;

  private final Deadline deadline;

  RdfReader(KnowledgeSettings settings, Deadline deadline) {
    this.settings = settings;
    this.deadline = deadline;
    this.jsonLd = ContextResolver.create(settings.jsonLd());
  }

  /** The document's triples, or null after reporting why it could not be read. */
  Graph read(DocumentInput in, KnowledgeFormat format, DiagnosticCollector collector) {
    if (format == KnowledgeFormat.RDF_XML && !XmlSafety.passes(in, collector)) {
      return null;
    }
    Graph graph = Graphs.newGraph();
    RiotReporter reporter = new RiotReporter(collector, in.name(), format == KnowledgeFormat.RDF_XML ? null : in.content());
    org.apache.jena.riot.RDFParserBuilder parser =
        RDFParser.create()
            .source(DeadlineInput.of(in.content(), deadline))
            .lang(lang(format))
            .base(in.base())
            .errorHandler(reporter);
    if (format == KnowledgeFormat.JSON_LD) {
      parser.context(jsonLd.jenaContext());
    }
    try {
      parser.parse(StreamRDFLib.graph(graph));
      return graph;
    } catch (RuntimeException e) {
      if (DeadlineInput.isExpiry(e, deadline)) {
        throw DeadlineInput.timedOut(in.name(), deadline);
      }
      // Titanium and the XML stack throw their own exceptions: still bad input, never a stack trace.
      reporter.failed(e);
      return null;
    }
  }

  private static Lang lang(KnowledgeFormat format) {
    return switch (format) {
      case TURTLE -> Lang.TURTLE;
      case N_TRIPLES -> Lang.NTRIPLES;
      case RDF_XML -> Lang.RDFXML;
      case JSON_LD -> Lang.JSONLD;
      default -> throw new IllegalArgumentException("not an RDF syntax: " + format);
    };
  }

  static Diagnostic unsafeXml(String name, String why) {
    return Diagnostic.error(
        SourceSpan.at(name, 1, 1),
        "xml-unsafe",
        "refused XML: " + why,
        "remove the DOCTYPE's external DTD and entities; internal entities for namespaces are fine");
  }
}
