package org.pddls.jena.context.internal;

import static org.pddls.jena.context.internal.JsonValues.JSON;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonValue;
import java.util.ArrayList;
import java.util.Collection;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.TermMapping;

/** PDDLS {@code :context} to JSON-LD {@code @context}; see {@code JsonLdContexts} for the mapping. */
public final class ContextToJsonLd {

  private ContextToJsonLd() {}

  public static JsonValue translate(Context c, Collection<String> namesUsed) {
    if (c == null) {
      return JsonValue.EMPTY_JSON_OBJECT;
    }
    Set<String> prefixes = prefixesUsed(c, namesUsed);
    List<JsonValue> parts = new ArrayList<>();
    Map<String, JsonValue> current = null;
    for (ContextEntry e : c.entries()) {
      if (e instanceof ContextReference r) {
        flush(current, parts);
        current = null;
        parts.add(JSON.createValue(r.document().text()));
      } else if (e instanceof TermMapping m) {
        if (current == null || current.containsKey(m.term())) {
          flush(current, parts);
          current = new LinkedHashMap<>();
        }
        current.put(m.term(), definition(m, prefixes));
      }
    }
    flush(current, parts);
    if (parts.isEmpty()) {
      return JsonValue.EMPTY_JSON_OBJECT;
    }
    if (parts.size() == 1) {
      return parts.get(0);
    }
    JsonArrayBuilder array = JSON.createArrayBuilder();
    parts.forEach(array::add);
    return array.build();
  }

  private static JsonValue definition(TermMapping m, Set<String> prefixes) {
    String iri = m.iri().text();
    if (prefixes.contains(m.term()) && Iris.isSimpleTerm(m.term()) && !Iris.endsWithGenDelim(iri)) {
      return JSON.createObjectBuilder().add("@id", iri).add("@prefix", true).build();
    }
    return JSON.createValue(iri);
  }

  private static void flush(Map<String, JsonValue> current, List<JsonValue> parts) {
    if (current != null) {
      JsonObjectBuilder o = JSON.createObjectBuilder();
      current.forEach(o::add);
      parts.add(o.build());
    }
  }

  /** Every {@code t} such that {@code t:suffix} is written as a term, an IRI of a mapping, or a name. */
  static Set<String> prefixesUsed(Context c, Collection<String> namesUsed) {
    Set<String> used = new HashSet<>();
    for (TermMapping m : c.termMappings()) {
      addPrefix(m.term(), used);
      addPrefix(m.iri().text(), used);
    }
    for (String name : namesUsed) {
      addPrefix(name, used);
    }
    return used;
  }

  private static void addPrefix(String text, Set<String> used) {
    String p = Iris.compactPrefix(text);
    if (p != null) {
      used.add(p);
    }
  }
}
