package org.pddls.jena.boundary;

import org.pddls.core.parser.internal.ParserEngine;

/** A class that breaks the module boundary on purpose: it names an internal class of pddls-core. */
final class Trespasser {
  private Trespasser() {}

  static Class<?> forbidden() {
    return ParserEngine.class;
  }
}
