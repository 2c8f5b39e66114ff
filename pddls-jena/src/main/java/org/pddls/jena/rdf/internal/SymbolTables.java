package org.pddls.jena.rdf.internal;

import static org.pddls.jena.json.internal.Keys.*;

import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.util.LinkedHashSet;
import java.util.Set;

/**
 * Collects the symbols of a PDDL-JSON document, split by the JSON-LD rule that gives them their IRI:
 * instance names (domain, problem, objects, constants) expand like {@code @type} values, so {@code @base}
 * applies; vocabulary names (types, predicates, functions, actions) like property keys, so it does not. The
 * vocabulary context declares the same split on the keys; this walk only needs to know which keys hold
 * which kind.
 */
final class SymbolTables {
  final Set<String> instance = new LinkedHashSet<>();
  final Set<String> vocabulary = new LinkedHashSet<>();

  private static final Set<String> INSTANCE_KEYS = Set.of(DOMAIN, PROBLEM, OBJECT, ARGUMENTS, LEFT, RIGHT, FLUENT_VALUE);
  private static final Set<String> VOCABULARY_KEYS =
      Set.of(TYPE_NAME, SUPERTYPE, OF_TYPE, EITHER, PREDICATE, FUNCTION, ACTION);

  static SymbolTables of(JsonObject document) {
    SymbolTables t = new SymbolTables();
    t.walk(document);
    return t;
  }

  private void walk(JsonValue v) {
    if (v instanceof JsonArray a) {
      a.forEach(this::walk);
    } else if (v instanceof JsonObject o) {
      o.forEach(
          (key, value) -> {
            if (INSTANCE_KEYS.contains(key)) {
              strings(value, instance);
            } else if (VOCABULARY_KEYS.contains(key)) {
              strings(value, vocabulary);
            }
            walk(value);
          });
    }
  }

  private static void strings(JsonValue v, Set<String> into) {
    if (v instanceof JsonString s) {
      into.add(s.getString());
    } else if (v instanceof JsonArray a) {
      a.forEach(item -> {
        if (item instanceof JsonString s) {
          into.add(s.getString());
        }
      });
    }
  }
}
