package org.pddls.jena.context.internal;

import com.apicatalog.jsonld.document.Document;

/** A context document, or why it could not be had. Exactly one of the two is non-null. */
public record LoadResult(Document document, String failure, String hint) {

  static LoadResult ok(Document document) {
    return new LoadResult(document, null, "");
  }

  static LoadResult refused(String failure, String hint) {
    return new LoadResult(null, failure, hint);
  }

  public boolean isOk() {
    return document != null;
  }
}
