package org.pddls.jena.rdf.internal;

import static org.pddls.jena.json.internal.Keys.*;

import jakarta.json.JsonArray;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonValue;
import java.util.Set;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.context.JsonLdContexts;
import org.pddls.jena.json.Jsons;
import org.pddls.jena.json.internal.JsonEncoder;
import org.pddls.jena.rdf.PddlVocabulary;

/**
 * PDDL-JSON-LD: the PDDL-JSON document with an {@code @context} and the two symbol tables.
 *
 * <p>The {@code @context} is an array: the vocabulary context (by IRI, served from the class path), then
 * a small local context, then the document's own {@code :context} translated by {@link JsonLdContexts}. The
 * local context sets {@code @base} to {@link PddlVocabulary#LOCAL}, so that a name the document's context
 * does not bind still gets an IRI (its local one) and survives the trip to RDF; the document's own
 * {@code @base} or {@code @vocab}, later in the array, win as JSON-LD says. It also rebinds the bare words
 * {@code pddl}, {@code pddls} and {@code xsd}: the vocabulary context needs them as prefixes to define its
 * terms, but a PDDL name {@code pddl} must not expand to the vocabulary's namespace.
 *
 * <p>The symbol tables map every name to itself under an {@code @index} container whose index is
 * {@code pddl:name}: in RDF each symbol's IRI gets its PDDL name as {@code pddl:name}, which is how the RDF
 * reader gives the model back its exact names.
 */
public final class JsonLdDocuments {
  private JsonLdDocuments() {}

  public static JsonObject of(PddlDocument document) {
    JsonObject json = JsonEncoder.encode(document);
    SymbolTables symbols = SymbolTables.of(json);
    JsonObjectBuilder b = Jsons.PROVIDER.createObjectBuilder().add(CONTEXT, context(document));
    json.forEach(b::add);
    b.add(INSTANCE_SYMBOLS, table(symbols.instance));
    b.add(VOCABULARY_SYMBOLS, table(symbols.vocabulary));
    return b.build();
  }

  /** The {@code @context} of the reference form: {@link #contextHead}'s items, then {@link #ownContext}. */
  static JsonArray context(PddlDocument document) {
    JsonArrayBuilder context = Jsons.PROVIDER.createArrayBuilder();
    contextHead().forEach(context::add);
    JsonValue own = ownContext(document);
    if (own != null) {
      context.add(own);
    }
    return context.build();
  }

  /** The start of every document's {@code @context}: the vocabulary context (by IRI) and the local context. */
  static JsonArray contextHead() {
    return Jsons.PROVIDER.createArrayBuilder().add(PddlVocabulary.CONTEXT_IRI).add(localContext()).build();
  }

  /** The document's own {@code :context} as JSON-LD, the last item of its {@code @context}; null if it has none. */
  static JsonValue ownContext(PddlDocument document) {
    return document.context() == null ? null : JsonLdContexts.toJsonLd(document.context());
  }

  private static JsonObject localContext() {
    String local = PddlVocabulary.LOCAL;
    return Jsons.PROVIDER.createObjectBuilder()
        .add("@base", local)
        .add("pddl", local + "pddl")
        .add("pddls", local + "pddls")
        .add("xsd", local + "xsd")
        .build();
  }

  private static JsonObject table(Set<String> names) {
    JsonObjectBuilder b = Jsons.PROVIDER.createObjectBuilder();
    names.forEach(n -> b.add(n, n));
    return b.build();
  }
}
