package org.pddls.jena.rdf.internal;

import static org.pddls.jena.json.internal.Keys.*;

import com.apicatalog.jsonld.JsonLdError;
import com.apicatalog.jsonld.JsonLdOptions;
import com.apicatalog.jsonld.context.ActiveContext;
import com.apicatalog.jsonld.expansion.Expansion;
import com.apicatalog.jsonld.json.JsonUtils;
import com.apicatalog.jsonld.loader.DocumentLoader;
import com.apicatalog.jsonld.processor.ProcessingRuntime;
import com.apicatalog.jsonld.uri.UriUtils;
import com.apicatalog.jsonld.uri.UriValidationPolicy;
import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.json.Jsons;

/**
 * The IRI each name of a document gets in its PDDL-JSON-LD (reference form): one JSON-LD expansion, by
 * Titanium, of a probe that carries the reference form's own {@code @context} and every name under a key of
 * each rule ({@code pddl:object} for instance names, {@code pddl:typeName} for vocabulary names), so that the
 * {@code :context} rules hold exactly as the processor applies them ({@link Expander}). The same probe gives
 * the default language of the document's strings (its context's {@code @language}), read from a plain string
 * under {@code pddl:name}.
 */
public final class NameIris {

  private final Map<String, String> instance;
  private final Map<String, String> vocabulary;
  private final String language;

  private NameIris(Map<String, String> instance, Map<String, String> vocabulary, String language) {
    this.instance = instance;
    this.vocabulary = vocabulary;
    this.language = language;
  }

  /** Thrown when the names cannot be expanded (a context reference that cannot be loaded, ...). */
  public static final class ExpansionException extends Exception {
    public ExpansionException(String message, Throwable cause) {
      super(message, cause);
    }
  }

  /** The IRI of an instance name (object, constant, domain, problem), or null when it has none. */
  public String instance(String name) {
    return instance.get(name);
  }

  /** The IRI of a vocabulary name (type, predicate, function, action), or null when it has none. */
  public String vocabulary(String name) {
    return vocabulary.get(name);
  }

  public Map<String, String> instanceIris() {
    return instance;
  }

  public Map<String, String> vocabularyIris() {
    return vocabulary;
  }

  /** The language tag of the document's plain strings, or null. */
  public String language() {
    return language;
  }

  /**
   * Expands names against the reference form's {@code @context} (the vocabulary context, the local context,
   * then the document's own {@code :context}). JSON-LD processes an array of contexts one after the other,
   * each on the active context the ones before it left; the head of the array is the same for every
   * document, so it is processed once, and each document's own context on top of it: the IRIs are those of
   * expanding the probe with the whole array, without building the vocabulary's hundred term definitions for
   * every document. Thread-safe: the processed head is only read (every context processed on it makes a copy).
   */
  public static final class Expander {
    private static final java.net.URI LOCAL_BASE = java.net.URI.create(org.pddls.jena.rdf.PddlVocabulary.LOCAL);
    private final JsonLdOptions options;
    private volatile ActiveContext head;

    /** @param loader the loader of every context document (the vocabulary context among them) */
    public Expander(DocumentLoader loader) {
      this.options = new JsonLdOptions(loader);
      // Nothing kept from one document to the next: each document's references are asked of the loader, as
      // a processor of its own would ask them.
      options.setContextCache(null);
      options.setDocumentCache(null);
    }

    public UriValidationPolicy uriValidation() {
      return options.getUriValidation();
    }

    /**
     * Expands the names; a name that does not expand to an IRI is an {@link ExpansionException}.
     *
     * @param instanceNames the document's instance names, in the order its symbol table lists them
     * @param vocabularyNames its vocabulary names
     */
    public NameIris of(PddlDocument document, Collection<String> instanceNames, Collection<String> vocabularyNames)
        throws ExpansionException {
      List<String> inst = new ArrayList<>(instanceNames);
      List<String> vocab = new ArrayList<>(vocabularyNames);
      var probe = Jsons.PROVIDER.createObjectBuilder();
      JsonValue own = JsonLdDocuments.ownContext(document);
      if (own != null) {
        // An array of one item: processed as it is as the last item of the whole array.
        probe.add(CONTEXT, Jsons.PROVIDER.createArrayBuilder().add(own));
      }
      probe.add(NAME, "probe");
      if (!inst.isEmpty()) {
        probe.add(OBJECT, Jsons.PROVIDER.createArrayBuilder(inst));
      }
      if (!vocab.isEmpty()) {
        probe.add(TYPE_NAME, Jsons.PROVIDER.createArrayBuilder(vocab));
      }
      JsonArray expanded;
      try {
        // What ExpansionProcessor.expand does with a document that has no URL, the options giving no base
        // and no expand context, from the processed head instead of the initial context. A relative context
        // reference resolves against the local namespace, as the JSON-LD path's base resolves it (a
        // loader maps that namespace to the document's folder).
        JsonValue value = Expansion.with(head(), probe.build(), null, LOCAL_BASE)
            .frameExpansion(false).ordered(options.isOrdered()).compute();
        if (value instanceof JsonObject o && o.size() == 1 && o.containsKey("@graph")) {
          value = o.get("@graph");
        }
        expanded = JsonUtils.isNull(value) ? JsonValue.EMPTY_JSON_ARRAY : JsonUtils.toJsonArray(value);
      } catch (JsonLdError e) {
        throw new ExpansionException(e.getMessage(), e);
      }
      JsonObject node = expanded.isEmpty() ? JsonValue.EMPTY_JSON_OBJECT : expanded.getJsonObject(0);
      return new NameIris(iris(node, OBJECT, inst), iris(node, TYPE_NAME, vocab), language(node));
    }

    private ActiveContext head() throws JsonLdError {
      ActiveContext h = head;
      if (h == null) {
        h = new ActiveContext(null, null, ProcessingRuntime.of(options)).newContext()
            .create(JsonLdDocuments.contextHead(), null);
        head = h;
      }
      return h;
    }
  }

  /** True when every name's IRI is absolute: JSON-LD's RDF leaves out the triples of a relative one. */
  public boolean allAbsolute(UriValidationPolicy validation) {
    return instance.values().stream().allMatch(iri -> UriUtils.isAbsoluteUri(iri, validation))
        && vocabulary.values().stream().allMatch(iri -> UriUtils.isAbsoluteUri(iri, validation));
  }

  private static Map<String, String> iris(JsonObject node, String key, List<String> names)
      throws ExpansionException {
    Map<String, String> out = new LinkedHashMap<>();
    if (names.isEmpty()) {
      return out;
    }
    List<String> iris = new ArrayList<>();
    if (node.get(Terms.expand(key)) instanceof JsonArray values) {
      for (JsonValue value : values) {
        JsonValue id = value instanceof JsonObject o ? o.get("@id") : null;
        iris.add(id instanceof JsonString s ? s.getString() : null);
      }
    }
    if (iris.size() != names.size()) {
      throw new ExpansionException("the names of the document do not all expand to IRIs", null);
    }
    for (int i = 0; i < names.size(); i++) {
      if (iris.get(i) == null) {
        throw new ExpansionException("the name " + names.get(i) + " does not expand to an IRI", null);
      }
      out.put(names.get(i), iris.get(i));
    }
    return out;
  }

  private static String language(JsonObject node) {
    if (node.get(Terms.expand(NAME)) instanceof JsonArray values && !values.isEmpty()
        && values.get(0) instanceof JsonObject value && value.get("@language") instanceof JsonString s) {
      return s.getString();
    }
    return null;
  }
}
