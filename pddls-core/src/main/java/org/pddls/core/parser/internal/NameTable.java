package org.pddls.core.parser.internal;

import java.util.HashMap;
import org.antlr.v4.runtime.Token;

/**
 * One String per distinct name of a document. A big problem repeats a few thousand names millions of times
 * and the model keeps them all, so the lookup hashes the token's characters in the source text and
 * allocates only for a name not seen before (no {@code getText()} per token).
 */
final class NameTable {

  /** The text the tokens index, or null when token indexes are not char indexes (supplementary chars). */
  private final String source;
  private final HashMap<String, String> byText = new HashMap<>();
  private String[] table = new String[1 << 10];
  private int size;

  NameTable(String source) {
    this.source = source;
  }

  String of(Token token) {
    int start = token.getStartIndex();
    int stop = token.getStopIndex();
    if (source == null || token.getType() == Token.EOF || start < 0 || stop < start || stop >= source.length()) {
      String text = token.getText();
      String known = byText.putIfAbsent(text, text);
      return known == null ? text : known;
    }
    int length = stop - start + 1;
    int hash = 0;
    for (int i = start; i <= stop; i++) {
      hash = 31 * hash + source.charAt(i);
    }
    int mask = table.length - 1;
    for (int slot = mix(hash) & mask; ; slot = (slot + 1) & mask) {
      String s = table[slot];
      if (s == null) {
        String text = source.substring(start, stop + 1);
        table[slot] = text;
        if (++size * 2 > table.length) {
          grow();
        }
        return text;
      }
      if (s.hashCode() == hash && s.length() == length && source.regionMatches(start, s, 0, length)) {
        return s;
      }
    }
  }

  private static int mix(int hash) {
    return hash ^ (hash >>> 16);
  }

  private void grow() {
    String[] old = table;
    table = new String[old.length * 2];
    int mask = table.length - 1;
    for (String s : old) {
      if (s != null) {
        int slot = mix(s.hashCode()) & mask;
        while (table[slot] != null) {
          slot = (slot + 1) & mask;
        }
        table[slot] = s;
      }
    }
  }
}
