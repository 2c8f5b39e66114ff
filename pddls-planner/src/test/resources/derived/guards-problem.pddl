; The vault is seen by g1 and the corridor by g2: the thief rings the hall's bell (g2 leaves), walks the
; corridor, rings the corridor's bell (g1 leaves) and takes the loot. Ringing in the wrong order blocks.
(define (problem guards-1) (:domain guards)
  (:objects hall corridor vault - room g1 g2 - guard)
  (:init (at hall) (door hall corridor) (door corridor hall) (door corridor vault) (door vault corridor)
    (on-duty g1) (on-duty g2) (sees g2 corridor) (sees g1 vault) (bell hall) (bell corridor) (loot vault))
  (:goal (and (has-loot) (safe hall))))
