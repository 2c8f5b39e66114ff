package org.pddls.server.internal;

import jakarta.json.JsonObject;
import jakarta.json.JsonValue;
import jakarta.json.stream.JsonParsingException;
import jakarta.servlet.http.HttpServletRequest;
import jakarta.servlet.http.HttpServletResponse;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.Locale;
import java.util.Optional;
import org.pddls.jena.json.JsonNesting;

/** Reading bounded JSON bodies and writing JSON answers. */
final class Http {

  private Http() {}

  /** The body as a JSON object, or the 4xx answer (413, 415, 400) that refuses it. */
  static Object readJson(HttpServletRequest req, long maxBody) throws IOException {
    String media = mediaType(req);
    if (!media.equals("application/json")) {
      discard(req, maxBody);
      return Answer.error(415, "invalid", "unsupported-media-type",
          "send the body as application/json (not '" + media + "')");
    }
    Object read = readBytes(req, maxBody);
    if (read instanceof Answer refused) {
      return refused;
    }
    ByteArrayOutputStream bytes = (ByteArrayOutputStream) read;
    int[] tooDeep = JsonNesting.firstTooDeep(bytes.toByteArray(), JsonNesting.MAX_DEPTH);
    if (tooDeep != null) {
      return Answer.error(400, "invalid", "bad-json", "the body nests deeper than " + JsonNesting.MAX_DEPTH
          + " levels (at line " + tooDeep[0] + ", column " + tooDeep[1] + ")");
    }
    try (var reader = Jsons.reader(new StringReader(bytes.toString(StandardCharsets.UTF_8)))) {
      JsonValue v = reader.readValue();
      if (v instanceof JsonObject o) {
        return o;
      }
      return Answer.error(400, "invalid", "bad-json", "the body must be a JSON object");
    } catch (JsonParsingException e) {
      return Answer.error(400, "invalid", "bad-json", "the body is not JSON: " + e.getMessage());
    } catch (RuntimeException e) {
      return Answer.error(400, "invalid", "bad-json", "the body is not JSON");
    }
  }

  /** The request's media type, lower case, without parameters; empty when none is given. */
  static String mediaType(HttpServletRequest req) {
    String type = Optional.ofNullable(req.getContentType()).orElse("").toLowerCase(Locale.ROOT);
    return type.split(";", 2)[0].trim();
  }

  /** The body's bytes (a {@link ByteArrayOutputStream}), or the 413 answer when it is over {@code maxBody}. */
  static Object readBytes(HttpServletRequest req, long maxBody) throws IOException {
    long declared = req.getContentLengthLong();
    if (declared > maxBody) {
      return tooLarge(req, maxBody, declared);
    }
    ByteArrayOutputStream bytes = new ByteArrayOutputStream();
    byte[] buffer = new byte[8192];
    try (InputStream in = req.getInputStream()) {
      int n;
      while ((n = in.read(buffer)) > 0) {
        bytes.write(buffer, 0, n);
        if (bytes.size() > maxBody) {
          return tooLarge(req, maxBody, -1);
        }
      }
    }
    return bytes;
  }

  /**
   * 413. A body up to a few times the limit is read and dropped first, so that the client, still sending,
   * gets the answer instead of a reset connection; a larger one is cut off.
   */
  private static Answer tooLarge(HttpServletRequest req, long maxBody, long declared) {
    discard(req, maxBody, declared);
    return Answer.error(413, "invalid", "body-too-large", "the body is larger than " + maxBody + " bytes");
  }

  /**
   * Reads and drops the body of a request refused before its body was read, up to a few times {@code
   * maxBody}: the client then gets the answer on a connection that stays usable, instead of one closed under
   * its next request.
   */
  static void discard(HttpServletRequest req, long maxBody) {
    discard(req, maxBody, req.getContentLengthLong());
  }

  private static void discard(HttpServletRequest req, long maxBody, long declared) {
    long drainable = Math.min(4 * maxBody, 64L << 20);
    if (declared <= drainable) {
      try (InputStream in = req.getInputStream()) {
        byte[] buffer = new byte[8192];
        long read = 0;
        int n;
        while (read <= drainable && (n = in.read(buffer)) > 0) {
          read += n;
        }
      } catch (IOException | IllegalStateException e) {
        // The client stopped sending, or the body was read already: the answer is the same.
      }
    }
  }

  static void write(HttpServletResponse resp, Answer answer) throws IOException {
    write(resp, answer.code(), "application/json", answer.body().toString());
  }

  static void write(HttpServletResponse resp, int code, String type, String text) throws IOException {
    byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
    resp.setStatus(code);
    resp.setContentType(type + "; charset=utf-8");
    resp.setContentLength(bytes.length);
    resp.getOutputStream().write(bytes);
  }

  /** Constant-time comparison of the Authorization header with the expected bearer token. */
  static boolean authorized(HttpServletRequest req, Optional<String> token) {
    if (token.isEmpty()) {
      return true;
    }
    String given = Optional.ofNullable(req.getHeader("Authorization")).orElse("");
    return MessageDigest.isEqual(given.getBytes(StandardCharsets.UTF_8),
        ("Bearer " + token.get()).getBytes(StandardCharsets.UTF_8));
  }
}
