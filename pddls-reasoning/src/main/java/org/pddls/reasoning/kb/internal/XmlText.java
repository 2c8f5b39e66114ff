package org.pddls.reasoning.kb.internal;

import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.Charset;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The start of an XML document as the XML parser will read it: the encoding found as XML 1.0 appendix F
 * says (byte order mark, else the first four bytes' family, then the declaration's {@code encoding}), so
 * that a check on the text sees what the parser sees whatever the document's encoding (UTF-8, UTF-16 with or
 * without a byte order mark, UTF-32, EBCDIC).
 */
final class XmlText {

  private static final Pattern ENCODING = Pattern.compile("^\\s*<\\?xml[^>]*?\\bencoding\\s*=\\s*[\"']([A-Za-z0-9._:-]+)[\"']");
  private static final Charset EBCDIC = charset("IBM037").orElse(StandardCharsets.ISO_8859_1);

  private XmlText() {}

  /** Up to {@code maxBytes} of {@code content} decoded; malformed input becomes U+FFFD. */
  static String head(byte[] content, int maxBytes) {
    int n = Math.min(content.length, maxBytes);
    Family f = family(content);
    String guess = decode(content, f.skip(), n, f.charset());
    Matcher m = ENCODING.matcher(guess);
    if (m.find() && f.declarationDecides()) {
      Optional<Charset> declared = charset(m.group(1));
      if (declared.isPresent() && !declared.get().equals(f.charset())) {
        return decode(content, f.skip(), n, declared.get());
      }
    }
    return guess;
  }

  /** The charset family of the first bytes, and how many bytes are a byte order mark. */
  private record Family(Charset charset, int skip, boolean declarationDecides) {}

  private static Family family(byte[] b) {
    int b0 = at(b, 0);
    int b1 = at(b, 1);
    int b2 = at(b, 2);
    int b3 = at(b, 3);
    if (b0 == 0x00 && b1 == 0x00 && b2 == 0xFE && b3 == 0xFF) {
      return new Family(charset("UTF-32BE").orElseThrow(), 4, false);
    }
    if (b0 == 0xFF && b1 == 0xFE && b2 == 0x00 && b3 == 0x00) {
      return new Family(charset("UTF-32LE").orElseThrow(), 4, false);
    }
    if (b0 == 0xFE && b1 == 0xFF) {
      return new Family(StandardCharsets.UTF_16BE, 2, false);
    }
    if (b0 == 0xFF && b1 == 0xFE) {
      return new Family(StandardCharsets.UTF_16LE, 2, false);
    }
    if (b0 == 0xEF && b1 == 0xBB && b2 == 0xBF) {
      return new Family(StandardCharsets.UTF_8, 3, false);
    }
    if (b0 == 0x00 && b1 == 0x00 && b2 == 0x00 && b3 == 0x3C) {
      return new Family(charset("UTF-32BE").orElseThrow(), 0, false);
    }
    if (b0 == 0x3C && b1 == 0x00 && b2 == 0x00 && b3 == 0x00) {
      return new Family(charset("UTF-32LE").orElseThrow(), 0, false);
    }
    if (b0 == 0x00 && b1 == 0x3C) {
      return new Family(StandardCharsets.UTF_16BE, 0, false);
    }
    if (b0 == 0x3C && b1 == 0x00) {
      return new Family(StandardCharsets.UTF_16LE, 0, false);
    }
    if (b0 == 0x4C && b1 == 0x6F && b2 == 0xA7 && b3 == 0x94) {
      return new Family(EBCDIC, 0, true);
    }
    return new Family(StandardCharsets.UTF_8, 0, true);
  }

  private static int at(byte[] b, int i) {
    return i < b.length ? b[i] & 0xFF : -1;
  }

  private static String decode(byte[] content, int from, int to, Charset charset) {
    CharsetDecoder decoder = charset.newDecoder()
        .onMalformedInput(CodingErrorAction.REPLACE)
        .onUnmappableCharacter(CodingErrorAction.REPLACE);
    try {
      CharBuffer out = decoder.decode(ByteBuffer.wrap(content, Math.min(from, to), Math.max(0, to - from)));
      return out.toString();
    } catch (java.nio.charset.CharacterCodingException e) {
      return new String(content, Math.min(from, to), Math.max(0, to - from), charset);
    }
  }

  private static Optional<Charset> charset(String name) {
    try {
      return Optional.of(Charset.forName(name));
    } catch (RuntimeException e) {
      return Optional.empty();
    }
  }
}
