package org.pddls.cli;

import com.apicatalog.jsonld.document.Document;
import com.apicatalog.jsonld.loader.DocumentLoader;
import java.io.OutputStream;
import java.net.URI;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import org.apache.jena.riot.Lang;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.rdf.JsonLdContextForm;
import org.pddls.jena.rdf.PddlRdf;
import org.pddls.jena.rdf.PddlRdfSettings;
import org.pddls.jena.rdf.PddlVocabulary;

/**
 * The RDF formats ({@code turtle}, {@code ntriples}) of a document whose {@code :context} references other
 * documents: its graph needs them, loaded under the command's context options (catalog, allowed folders
 * and remote prefixes). In the document's JSON-LD, a relative reference such as {@code "ctx.jsonld"} stands
 * under the local names' base; it means the file beside the input, as it does for {@code check}.
 */
final class LinkedRdfOutput {

  private static final Map<String, Lang> LANGS = Map.of("turtle", Lang.TURTLE, "ntriples", Lang.NTRIPLES);

  private LinkedRdfOutput() {}

  /**
   * Whether documents in {@code format} need their contexts loaded to be written: the RDF syntaxes, and
   * JSON-LD with its context embedded.
   */
  static boolean handles(String format) {
    return LANGS.containsKey(format.toLowerCase(Locale.ROOT)) || format.equalsIgnoreCase("jsonld");
  }

  static AtomicOutput.Content of(PddlDocument document, String format, Path input, ContextResolver contexts) {
    DocumentLoader guarded = contexts.documentLoader();
    Path folder = input.toAbsolutePath().normalize().getParent();
    DocumentLoader loader = (url, options) -> {
      String iri = url.toString();
      if (iri.startsWith(PddlVocabulary.LOCAL) && folder != null) {
        URI file = folder.resolve(iri.substring(PddlVocabulary.LOCAL.length())).normalize().toUri();
        Document d = guarded.loadDocument(file, options);
        return d;
      }
      return guarded.loadDocument(url, options);
    };
    PddlRdf rdf = PddlRdf.create(PddlRdfSettings.DEFAULT.withContextLoader(loader));
    Lang lang = LANGS.get(format.toLowerCase(Locale.ROOT));
    if (lang == null) {
      return (OutputStream out) -> rdf.writeJsonLd(document, JsonLdContextForm.EMBEDDED, out);
    }
    return (OutputStream out) -> rdf.writeRdf(rdf.toRdf(document), lang, out);
  }
}
