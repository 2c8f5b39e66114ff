package org.pddls.jena.rdf.internal;

import com.apicatalog.jsonld.JsonLdError;
import com.apicatalog.jsonld.JsonLdErrorCode;
import com.apicatalog.jsonld.document.Document;
import com.apicatalog.jsonld.document.JsonDocument;
import jakarta.json.JsonStructure;
import com.apicatalog.jsonld.loader.DocumentLoader;
import com.apicatalog.jsonld.loader.DocumentLoaderOptions;
import java.io.IOException;
import java.io.InputStream;
import java.net.URI;
import org.pddls.jena.rdf.PddlVocabulary;

/**
 * The JSON-LD document loader of every conversion: the vocabulary context comes from the class path, any
 * other document from the delegate, and with no delegate nothing is loaded at all. Titanium (and so Jena)
 * would otherwise fetch http, https and file contexts by default.
 */
public final class ClasspathContextLoader implements DocumentLoader {
  /** Parsed once: every conversion makes a loader; each loader wraps the (immutable) JSON in its own document. */
  private static final JsonStructure VOCABULARY = load(PddlVocabulary.CONTEXT_RESOURCE).getJsonContent().orElseThrow();

  private final DocumentLoader delegate;
  private final Document vocabulary = JsonDocument.of(VOCABULARY);
  private Document plan;

  public ClasspathContextLoader(DocumentLoader delegate) {
    this.delegate = delegate;
  }

  @Override
  public Document loadDocument(URI url, DocumentLoaderOptions options) throws JsonLdError {
    if (PddlVocabulary.CONTEXT_IRI.equals(url.toString())) {
      return vocabulary;
    }
    if (PddlVocabulary.PLAN_CONTEXT_IRI.equals(url.toString())) {
      if (plan == null) {
        plan = load(PddlVocabulary.PLAN_CONTEXT_RESOURCE);
      }
      return plan;
    }
    if (delegate == null) {
      throw new JsonLdError(JsonLdErrorCode.LOADING_REMOTE_CONTEXT_FAILED,
          "context " + url + " is not loaded: remote and file contexts are off (give a catalog or allow it)");
    }
    return delegate.loadDocument(url, options);
  }

  private static Document load(String resource) {
    try (InputStream in = ClasspathContextLoader.class.getResourceAsStream(resource)) {
      if (in == null) {
        throw new IllegalStateException("missing class path resource " + resource);
      }
      return JsonDocument.of(in);
    } catch (IOException | JsonLdError e) {
      throw new IllegalStateException("cannot read " + resource, e);
    }
  }
}
