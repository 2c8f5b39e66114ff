package org.pddls.jena.rdf;

import com.apicatalog.jsonld.JsonLdOptions;
import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.io.OutputStream;
import java.io.StringReader;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Consumer;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.riot.RiotException;
import org.apache.jena.riot.lang.LangJSONLD11;
import org.apache.jena.sparql.util.Context;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.XSD;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.context.JsonLdContexts;
import org.pddls.jena.json.PddlJson;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.rdf.internal.ClasspathContextLoader;
import org.pddls.jena.rdf.internal.EmbeddedJsonLd;
import org.pddls.jena.rdf.internal.GraphReader;
import org.pddls.jena.rdf.internal.GraphWriter;
import org.pddls.jena.rdf.internal.JsonLdDocuments;
import org.pddls.jena.rdf.internal.NameIris;
import org.pddls.jena.rdf.internal.RiotDiagnostics;

/**
 * PDDL-JSON-LD and RDF: a document as JSON-LD (PDDL-JSON plus an {@code @context}), that JSON-LD as RDF
 * through Jena's JSON-LD 1.1 reader (Titanium) with a document loader that serves the vocabulary context
 * from the class path and loads nothing else unless the settings give a loader, and an RDF graph back as a
 * model. Thread-safe.
 */
public final class PddlRdf {
  private final PddlRdfSettings settings;
  /** The names' IRIs of every document converted: the vocabulary context processed once for all of them. */
  private final NameIris.Expander names;

  private PddlRdf(PddlRdfSettings settings) {
    this.settings = settings;
    this.names = new NameIris.Expander(new ClasspathContextLoader(settings.contextLoader()));
  }

  public static PddlRdf create() {
    return new PddlRdf(PddlRdfSettings.DEFAULT);
  }

  public static PddlRdf create(PddlRdfSettings settings) {
    return new PddlRdf(settings);
  }

  /** The PDDL-JSON-LD document with its context embedded ({@link JsonLdContextForm#EMBEDDED}). */
  public JsonObject toJsonLd(PddlDocument document) {
    return toJsonLd(document, JsonLdContextForm.EMBEDDED);
  }

  /**
   * The PDDL-JSON-LD document with its context in the given form. Both give the graph {@link #toRdf}
   * gives.
   *
   * @throws PddlRdfException ({@code context-unavailable}) when the context is to be embedded and a context
   *     document it references cannot be loaded
   */
  public JsonObject toJsonLd(PddlDocument document, JsonLdContextForm form) {
    if (form == JsonLdContextForm.REFERENCE) {
      return JsonLdDocuments.of(document);
    }
    try {
      return EmbeddedJsonLd.of(document, names);
    } catch (EmbeddedJsonLd.ExpansionException e) {
      DiagnosticCollector collector = collector(ErrorHandler.silent());
      collector.report(Diagnostic.error(SourceSpan.at(document.span().file(), 0, 0), "context-unavailable",
          "cannot embed the JSON-LD context: " + e.getMessage(),
          "give the context documents it references (a catalog), or write the reference form (--context reference)"));
      collector.throwIfErrors();
      throw new IllegalStateException("unreachable: an error was reported");
    }
  }

  public String toJsonLdText(PddlDocument document) {
    return toJsonLdText(document, JsonLdContextForm.EMBEDDED);
  }

  public String toJsonLdText(PddlDocument document, JsonLdContextForm form) {
    return PddlJson.toText(toJsonLd(document, form), true);
  }

  /** Writes the PDDL-JSON-LD text of the document (UTF-8) with its context in the given form. */
  public void writeJsonLd(PddlDocument document, JsonLdContextForm form, OutputStream out) {
    PddlJson.writeText(toJsonLdText(document, form), out);
  }

  /**
   * The RDF graph of a document: the graph its JSON-LD (reference form) expands to, written straight from the
   * model ({@link #writeTriples}).
   */
  public Model toRdf(PddlDocument document) {
    Model model = withPrefixes(ModelFactory.createDefaultModel());
    contextPrefixes(document, model);
    Graph graph = model.getGraph();
    writeTriples(document, graph::add);
    return model;
  }

  /**
   * The prefixes Jena's JSON-LD reader takes from a document's context, for Turtle that reads as it did
   * through JSON-LD: each term bound to an IRI ending in {@code /}, {@code #} or {@code :}, and
   * {@code @vocab} as the empty prefix.
   */
  private static void contextPrefixes(PddlDocument document, Model model) {
    if (document.context() == null) {
      return;
    }
    JsonValue context = JsonLdContexts.toJsonLd(document.context());
    List<JsonValue> parts = context instanceof JsonArray a ? a : List.of(context);
    for (JsonValue part : parts) {
      if (part instanceof JsonObject o) {
        o.forEach((term, value) -> {
          if (value instanceof JsonString iri && !iri.getString().isEmpty()
              && "/#:".indexOf(iri.getString().charAt(iri.getString().length() - 1)) >= 0) {
            if (term.equals("@vocab")) {
              model.setNsPrefix("", iri.getString());
            } else if (!term.startsWith("@")) {
              model.setNsPrefix(term, iri.getString());
            }
          }
        });
      }
    }
  }

  /**
   * The triples of {@link #toRdf} to a sink, without a model in between. The names get their IRIs from one
   * JSON-LD expansion of the document's context; the rest is written from the model by the vocabulary
   * context's definitions. A document whose names do not all expand to absolute IRIs (which JSON-LD's RDF
   * leaves out), or whose context cannot be loaded, goes through {@link #toRdfThroughJsonLd} instead, which
   * gives the same graph, or the same error.
   */
  public void writeTriples(PddlDocument document, Consumer<Triple> sink) {
    GraphWriter.Symbols symbols = GraphWriter.symbols(document);
    NameIris iris = null;
    try {
      iris = names.of(document, symbols.instance(), symbols.vocabulary());
    } catch (NameIris.ExpansionException e) {
      // reported by the JSON-LD path below, exactly as it reports it
    }
    if (iris != null && iris.allAbsolute(names.uriValidation())) {
      GraphWriter.write(document, symbols, iris, sink);
    } else {
      toRdfThroughJsonLd(document).getGraph().find().forEachRemaining(sink);
    }
  }

  /**
   * The RDF graph of a document by the JSON-LD processor: its PDDL-JSON-LD (reference form) printed and
   * expanded by Titanium. This is what {@link #toRdf} means; it is kept for the documents {@link #toRdf}
   * hands over and as the reference the direct writer is tested against.
   */
  public Model toRdfThroughJsonLd(PddlDocument document) {
    return jsonLdToRdf(PddlJson.toText(JsonLdDocuments.of(document), false), "<document>", ErrorHandler.silent());
  }

  /** JSON-LD text to RDF; syntax and JSON-LD errors go to the handler and end in a {@link PddlRdfException}. */
  public Model jsonLdToRdf(String jsonLd, String sourceName, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    Model model = withPrefixes(ModelFactory.createDefaultModel());
    try {
      RDFParser.create()
          .source(new StringReader(jsonLd))
          .lang(Lang.JSONLD11)
          .base(PddlVocabulary.LOCAL)
          .context(jsonLdContext())
          .errorHandler(RiotDiagnostics.to(collector, sourceName))
          .parse(model);
    } catch (RiotException e) {
      RiotDiagnostics.failed(collector, sourceName, e);
    }
    collector.throwIfErrors();
    return model;
  }

  /** Reads an RDF file (Turtle, N-Triples, JSON-LD, ... by {@code lang}). */
  public Model readRdf(Path file, Lang lang, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    Model model = ModelFactory.createDefaultModel();
    try {
      RDFParser.create()
          .source(file)
          .lang(lang)
          .context(jsonLdContext())
          .errorHandler(RiotDiagnostics.to(collector, file.toString()))
          .parse(model);
    } catch (RiotException e) {
      RiotDiagnostics.failed(collector, file.toString(), e);
    }
    collector.throwIfErrors();
    return model;
  }

  /** The model a graph holds; every problem of the graph is reported, then a {@link PddlRdfException}. */
  public PddlDocument fromRdf(Model model, String sourceName, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    PddlDocument d = GraphReader.read(model, sourceName, collector);
    collector.throwIfErrors();
    return d;
  }

  public void writeRdf(Model model, Lang lang, OutputStream out) {
    RDFDataMgr.write(out, withPrefixes(model), lang);
  }

  /** The prefixes written in Turtle: the vocabularies and the local names. */
  public static Model withPrefixes(Model model) {
    model.setNsPrefix("pddl", PddlVocabulary.PDDL);
    model.setNsPrefix("pddls", PddlVocabulary.PDDLS);
    model.setNsPrefix("local", PddlVocabulary.LOCAL);
    model.setNsPrefix("rdf", RDF.getURI());
    model.setNsPrefix("xsd", XSD.getURI());
    return model;
  }

  private Context jsonLdContext() {
    Context context = new Context();
    context.set(LangJSONLD11.JSONLD_OPTIONS, jsonLdOptions());
    return context;
  }

  private JsonLdOptions jsonLdOptions() {
    // Not new JsonLdOptions(): that initialises Titanium's default loader and its https client.
    return new JsonLdOptions(new ClasspathContextLoader(settings.contextLoader()));
  }

  private DiagnosticCollector collector(ErrorHandler handler) {
    return new DiagnosticCollector(handler, settings.maxErrors(), PddlRdfException::new);
  }
}
