package org.pddls.jena.rdf.internal;

import static org.pddls.jena.json.internal.Keys.*;

import jakarta.json.JsonArray;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.io.IOException;
import java.io.InputStream;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.json.Jsons;
import org.pddls.jena.json.internal.JsonEncoder;
import org.pddls.jena.rdf.PddlVocabulary;

/**
 * PDDL-JSON-LD that carries its whole context and uses only what every mainstream JSON-LD processor
 * (Titanium, jsonld.js, pyld, rdflib) reads alike: an array of two context objects with plain term
 * definitions ({@code @id}, {@code @type: @vocab}, {@code @type: @id}, {@code @container: @list}, a datatype),
 * node objects with absolute {@code @id}s, and nothing to fetch. No property-valued {@code @index}, no scoped
 * contexts, no {@code @base}.
 *
 * <p>The first object is the vocabulary context ({@code pddl-context.jsonld}) without its scoped contexts
 * and index containers. The second binds every name of the document as a term to the IRI the reference
 * form ({@link JsonLdDocuments}) gives it: those IRIs are computed by expanding the names with the reference
 * form's own context, so the graph is the one {@code --to turtle} writes. The symbol tables are lists of
 * nodes {@code {"@id": IRI, "pddl:name": NAME}}, which give the same triples as the reference form's
 * index containers. It comes second so that a name such as {@code pddl} does not redefine the prefix the
 * vocabulary's terms were made with.
 *
 * <p>One document's name has one IRI: a name that is both an instance name and a vocabulary name and that
 * the reference form gives two IRIs (only when the document's context sets {@code @base}) gets its instance
 * IRI in both places.
 */
public final class EmbeddedJsonLd {
  private EmbeddedJsonLd() {}

  private static final JsonObject VOCABULARY = vocabularyContext();

  /** Thrown when the names cannot be expanded (a context reference that cannot be loaded, ...). */
  public static final class ExpansionException extends Exception {
    public ExpansionException(String message, Throwable cause) {
      super(message, cause);
    }
  }

  public static JsonObject of(PddlDocument document, NameIris.Expander expander) throws ExpansionException {
    JsonObject json = JsonEncoder.encode(document);
    SymbolTables symbols = SymbolTables.of(json);
    JsonArray referenceContext = JsonLdDocuments.context(document);
    NameIris iris;
    try {
      iris = expander.of(document, symbols.instance, symbols.vocabulary);
    } catch (NameIris.ExpansionException e) {
      throw new ExpansionException(e.getMessage(), e);
    }
    Map<String, String> instanceIris = iris.instanceIris();
    Map<String, String> vocabularyIris = iris.vocabularyIris();

    Map<String, String> terms = new LinkedHashMap<>(instanceIris);
    vocabularyIris.forEach(terms::putIfAbsent);
    JsonObjectBuilder names = Jsons.PROVIDER.createObjectBuilder();
    language(referenceContext, names);
    terms.forEach((name, iri) -> names.add(name, term(iri)));

    JsonObjectBuilder b = Jsons.PROVIDER.createObjectBuilder()
        .add(CONTEXT, Jsons.PROVIDER.createArrayBuilder().add(VOCABULARY).add(names));
    json.forEach(b::add);
    b.add(INSTANCE_SYMBOLS, table(instanceIris));
    b.add(VOCABULARY_SYMBOLS, table(vocabularyIris));
    return b.build();
  }

  /**
   * A name's IRI as a term definition. An IRI ending in a gen-delim would make the term a prefix in JSON-LD
   * 1.1, so that another IRI {@code name:...} of the document could be read as a compact IRI: such terms are
   * marked as no prefix.
   */
  private static JsonValue term(String iri) {
    char last = iri.isEmpty() ? ' ' : iri.charAt(iri.length() - 1);
    if (":/?#[]@".indexOf(last) >= 0) {
      return Jsons.PROVIDER.createObjectBuilder().add("@id", iri).add("@prefix", false).build();
    }
    return Jsons.PROVIDER.createValue(iri);
  }

  private static JsonArray table(Map<String, String> iris) {
    JsonArrayBuilder a = Jsons.PROVIDER.createArrayBuilder();
    iris.forEach((name, iri) -> a.add(Jsons.PROVIDER.createObjectBuilder().add("@id", iri).add(NAME, name)));
    return a.build();
  }

  /** The document's own {@code @language} and {@code @direction}, which give its strings their tags. */
  private static void language(JsonArray context, JsonObjectBuilder into) {
    for (JsonValue v : context) {
      List<JsonValue> parts = v instanceof JsonArray a ? a : List.of(v);
      for (JsonValue part : parts) {
        if (part instanceof JsonObject o) {
          for (String key : List.of("@language", "@direction")) {
            if (o.containsKey(key)) {
              into.add(key, o.get(key));
            }
          }
        }
      }
    }
  }

  /** The vocabulary context without what processors read differently: scoped contexts, index containers. */
  private static JsonObject vocabularyContext() {
    JsonObject file;
    try (InputStream in = EmbeddedJsonLd.class.getResourceAsStream(PddlVocabulary.CONTEXT_RESOURCE)) {
      if (in == null) {
        throw new IllegalStateException("missing class path resource " + PddlVocabulary.CONTEXT_RESOURCE);
      }
      file = Jsons.PROVIDER.createReader(in).readObject();
    } catch (IOException e) {
      throw new IllegalStateException("cannot read " + PddlVocabulary.CONTEXT_RESOURCE, e);
    }
    Set<String> tables = Set.of(INSTANCE_SYMBOLS, VOCABULARY_SYMBOLS);
    JsonObjectBuilder b = Jsons.PROVIDER.createObjectBuilder();
    file.getJsonObject(CONTEXT).forEach((term, definition) -> {
      if (definition instanceof JsonObject d) {
        JsonObjectBuilder plain = Jsons.PROVIDER.createObjectBuilder();
        d.forEach((k, v) -> {
          boolean index = k.equals("@index") || (k.equals("@container") && v instanceof JsonString s
              && s.getString().equals("@index"));
          boolean vocab = tables.contains(term) && k.equals("@type");
          if (!k.equals("@context") && !index && !vocab) {
            plain.add(k, v);
          }
        });
        b.add(term, plain);
      } else {
        b.add(term, definition);
      }
    });
    return b.build();
  }
}
