package org.pddls.jena.context;

import jakarta.json.JsonValue;
import java.util.Collection;
import java.util.List;
import org.pddls.core.model.Context;
import org.pddls.core.model.IriRef;
import org.pddls.jena.context.internal.ContextFromJsonLd;
import org.pddls.jena.context.internal.ContextToJsonLd;
import org.pddls.jena.context.internal.IriForms;

/**
 * Translates between the PDDLS {@link Context} model and a JSON-LD 1.1 {@code @context} value.
 *
 * <p>PDDLS to JSON-LD: term mappings become members {@code "term": "IRI"} of an object; a term used as a
 * prefix ({@code t:suffix} somewhere) whose IRI does not end in a gen-delim becomes {@code {"@id": "IRI",
 * "@prefix": true}} so that JSON-LD 1.1 treats it as the prefix the PDDLS author meant; references become
 * strings. Entries keep their written order: a context of mappings only is one object, a lone reference is
 * its string, anything else an array ({@code ["ref", {...}, "ref2", {...}]}). A term written twice starts a
 * new object, so that nothing is lost (JSON-LD then lets the later one win; the resolver reports it).
 *
 * <p>JSON-LD to PDDLS: the inverse. A JSON string does not say how the IRI was written, so the form is
 * derived from the text ({@link #canonicalForm(String, boolean)}): {@code fromJsonLd(toJsonLd(c))} equals
 * {@code c} whenever {@code c}'s IRIs are written in their canonical forms, and equals {@link
 * #canonicalize(Context) canonicalize(c)} always.
 */
public final class JsonLdContexts {

  private JsonLdContexts() {}

  /** The {@code @context} value of a context; prefixes are detected from the context's own IRIs only. */
  public static JsonValue toJsonLd(Context c) {
    return ContextToJsonLd.translate(c, List.of());
  }

  /**
   * As {@link #toJsonLd(Context)}, also treating every {@code t:suffix} among {@code namesUsed} (PDDL names,
   * JSON keys of a document) as a use of term {@code t} as a prefix.
   */
  public static JsonValue toJsonLd(Context c, Collection<String> namesUsed) {
    return ContextToJsonLd.translate(c, namesUsed);
  }

  /**
   * Reads a JSON-LD {@code @context} value (string, object or array of those) as a PDDLS context. Spans name
   * {@code sourceName} without a position.
   *
   * @throws ContextException if the value uses JSON-LD features PDDLS cannot write (null, type coercion,
   *     containers, scoped contexts, ...)
   */
  public static Context fromJsonLd(JsonValue v, String sourceName) {
    return ContextFromJsonLd.translate(v, sourceName);
  }

  /**
   * The form {@link #fromJsonLd} gives an IRI: for a term mapping, {@code BARE} when the text is one PDDL
   * token, otherwise {@code ANGLE} when it has no character an angle IRI cannot hold, otherwise {@code
   * QUOTED}; for a reference, {@code ANGLE} for an absolute IRI ({@code scheme:...}), {@code QUOTED} for a
   * file name or relative reference.
   */
  public static IriRef.Form canonicalForm(String text, boolean reference) {
    return IriForms.canonical(text, reference);
  }

  /** The same context with every IRI in its canonical form: what a JSON-LD round trip gives back. */
  public static Context canonicalize(Context c) {
    return IriForms.canonicalize(c);
  }
}
