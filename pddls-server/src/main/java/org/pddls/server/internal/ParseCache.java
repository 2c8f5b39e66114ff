package org.pddls.server.internal;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BiFunction;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.Severity;

/**
 * The models of texts the server parsed lately, so that a client that sends the same domain (or problem)
 * with every request does not pay for parsing it again. A text is the same when its request name
 * ({@code domains[0]}, {@code problem}: the source of its spans) and its characters are; only texts that
 * parsed without errors are kept, with the warnings their parse reported, which are reported again on
 * every use. Models are immutable, so workers share them. Bounded in entries and in the size of a text.
 */
final class ParseCache {

  /** Texts larger than this are parsed every time: comparing them costs little, keeping them much. */
  static final int MAX_TEXT = 256 * 1024;

  private record Key(String source, String text) {}

  private record Parsed(Object model, List<Diagnostic> warnings) {}

  private final Map<Key, Parsed> recent;

  ParseCache(int entries) {
    this.recent = new LinkedHashMap<>(entries * 2, 0.75f, true) {
      private static final long serialVersionUID = 1L;

      @Override
      protected boolean removeEldestEntry(Map.Entry<Key, Parsed> eldest) {
        return size() > entries;
      }
    };
  }

  /**
   * The model of {@code text} read as {@code source}: kept, or parsed by {@code parse} (which reports to the
   * handler it is given and throws on errors); every diagnostic goes to {@code handler}.
   */
  <T> T get(String source, String text, ErrorHandler handler, BiFunction<String, ErrorHandler, T> parse,
      Class<T> type) {
    if (text.length() > MAX_TEXT) {
      return parse.apply(text, handler);
    }
    Key key = new Key(source, text);
    Parsed kept;
    synchronized (recent) {
      kept = recent.get(key);
    }
    if (kept != null) {
      kept.warnings().forEach(handler::report);
      return type.cast(kept.model());
    }
    List<Diagnostic> reported = new ArrayList<>();
    T model = parse.apply(text, d -> {
      reported.add(d);
      handler.report(d);
    });
    if (reported.stream().allMatch(d -> d.severity() == Severity.WARNING)) {
      synchronized (recent) {
        recent.put(key, new Parsed(model, List.copyOf(reported)));
      }
    }
    return model;
  }
}
