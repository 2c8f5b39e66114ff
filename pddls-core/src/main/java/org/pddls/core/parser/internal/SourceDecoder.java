package org.pddls.core.parser.internal;

import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;

/**
 * Strict UTF-8 decoding: malformed or unmappable input is an error at the line and column of its first bad
 * byte, never a silent replacement character. A leading byte order mark is dropped.
 */
final class SourceDecoder {

  private SourceDecoder() {}

  /** The text, or {@code null} after reporting why there is none. */
  static String decode(byte[] bytes, Spans spans, ErrorHandler errors) {
    CharsetDecoder decoder =
        StandardCharsets.UTF_8
            .newDecoder()
            .onMalformedInput(CodingErrorAction.REPORT)
            .onUnmappableCharacter(CodingErrorAction.REPORT);
    ByteBuffer in = ByteBuffer.wrap(bytes);
    CharBuffer out = CharBuffer.allocate(bytes.length);
    CoderResult result = decoder.decode(in, out, true);
    if (result.isUnderflow()) {
      result = decoder.flush(out);
    }
    if (result.isError()) {
      reportBadByte(bytes, in.position(), spans, errors);
      return null;
    }
    out.flip();
    return withoutBom(out.toString());
  }

  static String withoutBom(String text) {
    return !text.isEmpty() && text.charAt(0) == '\uFEFF' ? text.substring(1) : text;
  }

  private static void reportBadByte(byte[] bytes, int offset, Spans spans, ErrorHandler errors) {
    int lineStart = 0;
    int line = 1;
    for (int i = 0; i < offset; i++) {
      if (LineEnds.endsLine(bytes, i)) {
        line++;
        lineStart = i + 1;
      }
    }
    int column = 1 + codePoints(bytes, lineStart, offset);
    if (line == 1 && hasBom(bytes)) {
      column--; // the byte order mark is no character of the text
    }
    errors.report(
        Diagnostic.error(
            spans.at(line, column),
            "invalid-utf8",
            String.format("invalid UTF-8: byte 0x%02X cannot start or continue a character", bytes[offset] & 0xFF),
            "save the file as UTF-8"));
  }

  private static boolean hasBom(byte[] bytes) {
    return bytes.length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB && (bytes[2] & 0xFF) == 0xBF;
  }

  private static int codePoints(byte[] bytes, int from, int to) {
    try {
      CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder();
      String prefix = decoder.decode(ByteBuffer.wrap(bytes, from, to - from)).toString();
      return prefix.codePointCount(0, prefix.length());
    } catch (CharacterCodingException e) {
      return to - from; // cannot happen: the prefix decoded once already
    }
  }
}
