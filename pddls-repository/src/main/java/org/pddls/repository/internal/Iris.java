package org.pddls.repository.internal;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;

/** Hashes and the IRIs minted for names a context leaves unbound. */
public final class Iris {

  private Iris() {}

  public static String sha256(byte[] bytes) {
    try {
      return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
    } catch (NoSuchAlgorithmException e) {
      throw new IllegalStateException("SHA-256 is part of every Java platform", e);
    }
  }

  public static String sha256(String text) {
    return sha256(text.getBytes(StandardCharsets.UTF_8));
  }

  /** A name made safe as one IRI path segment (PDDL names are letters, digits, {@code -} and {@code _}). */
  public static String segment(String name) {
    StringBuilder sb = new StringBuilder();
    for (char c : name.toCharArray()) {
      if (Character.isLetterOrDigit(c) || c == '-' || c == '_' || c == '.') {
        sb.append(c);
      } else {
        sb.append('%').append(String.format("%02X", (int) c & 0xFF));
      }
    }
    return sb.toString();
  }

  /**
   * The IRI of a name its domain's context does not bind: local to that domain by name (lower case, as PDDL
   * names are case-insensitive), so that it matches only itself, and stable across versions.
   */
  public static String local(String domainName, String kind, String name) {
    return RepoVocabulary.BASE + "local:" + segment(domainName.toLowerCase(java.util.Locale.ROOT)) + "/" + kind
        + "/" + segment(name.toLowerCase(java.util.Locale.ROOT));
  }

  /** The namespace of an IRI: up to and including its last {@code #} or {@code /}. */
  public static String namespace(String iri) {
    int cut = Math.max(iri.lastIndexOf('#'), iri.lastIndexOf('/'));
    if (cut <= 0) {
      int colon = iri.indexOf(':');
      return colon > 0 ? iri.substring(0, colon + 1) : iri;
    }
    return iri.substring(0, cut + 1);
  }
}
