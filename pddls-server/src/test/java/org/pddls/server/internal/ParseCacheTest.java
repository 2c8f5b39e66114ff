package org.pddls.server.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BiFunction;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;

/** A text is parsed once per request name; its warnings come with every use; texts with errors are not kept. */
class ParseCacheTest {

  private final AtomicInteger parses = new AtomicInteger();

  /** Stands for the parser: a warning for texts with "w", an error for texts with "e". */
  private final BiFunction<String, ErrorHandler, Object> parse = (text, handler) -> {
    parses.incrementAndGet();
    if (text.contains("w")) {
      handler.report(Diagnostic.warning(SourceSpan.at("d", 1, 1), "w", "a warning", ""));
    }
    if (text.contains("e")) {
      handler.report(Diagnostic.error(SourceSpan.at("d", 1, 1), "e", "an error", ""));
    }
    return new Object();
  };

  @Test
  void theSameTextUnderTheSameNameIsParsedOnceAndItsWarningsComeEachTime() {
    ParseCache cache = new ParseCache(4);
    List<Diagnostic> first = new ArrayList<>();
    List<Diagnostic> second = new ArrayList<>();
    Object a = cache.get("domains[0]", "(w)", first::add, parse, Object.class);
    Object b = cache.get("domains[0]", "(w)", second::add, parse, Object.class);
    assertSame(a, b);
    assertEquals(1, parses.get());
    assertEquals(first, second);
    assertEquals(1, second.size());
  }

  @Test
  void anotherNameOrAnErrorMeansAnotherParse() {
    ParseCache cache = new ParseCache(4);
    cache.get("domains[0]", "(a)", ErrorHandler.silent(), parse, Object.class);
    cache.get("domains[1]", "(a)", ErrorHandler.silent(), parse, Object.class);
    assertEquals(2, parses.get());
    List<Diagnostic> errors = new ArrayList<>();
    cache.get("problem", "(e)", errors::add, parse, Object.class);
    cache.get("problem", "(e)", errors::add, parse, Object.class);
    assertEquals(4, parses.get());
    assertEquals(2, errors.size());
  }

  @Test
  void theLeastRecentlyUsedTextGoesFirst() {
    ParseCache cache = new ParseCache(2);
    cache.get("p", "(1)", ErrorHandler.silent(), parse, Object.class);
    cache.get("p", "(2)", ErrorHandler.silent(), parse, Object.class);
    cache.get("p", "(1)", ErrorHandler.silent(), parse, Object.class);
    cache.get("p", "(3)", ErrorHandler.silent(), parse, Object.class);
    cache.get("p", "(1)", ErrorHandler.silent(), parse, Object.class);
    assertEquals(3, parses.get());
    cache.get("p", "(2)", ErrorHandler.silent(), parse, Object.class);
    assertEquals(4, parses.get());
  }
}
