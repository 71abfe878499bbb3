<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR" sourcelanguage="en">
<context>
    <name>AddKeyframeCommand</name>
    <message>
        <source>Add Keyframe at Frame %1</source>
        <translation>Ajouter une clé à l’image %1</translation>
    </message>
</context>
<context>
    <name>AddStrokeCommand</name>
    <message>
        <source>Draw Stroke</source>
        <translation>Tracer un trait</translation>
    </message>
</context>
<context>
    <name>BodyLineNames</name>
    <message>
        <source>Head</source>
        <translation>Tête</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>Main gauche</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>Main droite</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Pied gauche</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Pied droit</translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <extracomment>A body line between two extremities, e.g. &quot;Head – Left foot&quot;.</extracomment>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <source>Left arm</source>
        <translation>Bras gauche</translation>
    </message>
    <message>
        <source>Right arm</source>
        <translation>Bras droit</translation>
    </message>
    <message>
        <source>Left leg</source>
        <translation>Jambe gauche</translation>
    </message>
    <message>
        <source>Right leg</source>
        <translation>Jambe droite</translation>
    </message>
    <message>
        <source>Neck</source>
        <translation>Cou</translation>
    </message>
    <message>
        <source>Spine</source>
        <translation>Colonne</translation>
    </message>
    <message>
        <source>Limb from %1</source>
        <extracomment>A limb line of a rig without a humanoid map, from the named joint out to its tip.</extracomment>
        <translation>Membre depuis %1</translation>
    </message>
</context>
<context>
    <name>CanvasActions</name>
    <message>
        <source>Load Reference Image</source>
        <translation>Charger une image de référence</translation>
    </message>
    <message>
        <source>Images (%1)</source>
        <translation>Images (%1)</translation>
    </message>
    <message>
        <source>%1 is not an image Linea can read.</source>
        <translation>%1 n’est pas une image que Linea sait lire.</translation>
    </message>
    <message>
        <source>Reference Image Opacity</source>
        <translation>Opacité de l’image de référence</translation>
    </message>
    <message>
        <source>This frame shows no reference image.</source>
        <translation>Cette image n’affiche aucune image de référence.</translation>
    </message>
    <message>
        <source>Opacity (%):</source>
        <translation>Opacité (%) :</translation>
    </message>
    <message>
        <source>Reference Image</source>
        <translation>Image de référence</translation>
    </message>
</context>
<context>
    <name>ChangeCharacterCommand</name>
    <message>
        <source>Change Character</source>
        <translation>Changer de personnage</translation>
    </message>
</context>
<context>
    <name>CoreMessage</name>
    <message>
        <source>stroke has no points; draw a line</source>
        <translation>le trait n’a aucun point ; tracez une ligne</translation>
    </message>
    <message>
        <source>stroke point %1 is not a finite number</source>
        <translation>le point %1 du trait n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>stroke has 1 point; draw a longer line</source>
        <translation>le trait n’a qu’un point ; tracez une ligne plus longue</translation>
    </message>
    <message>
        <source>stroke has 1 distinct point; draw a longer line</source>
        <translation>le trait n’a qu’un point distinct ; tracez une ligne plus longue</translation>
    </message>
    <message>
        <source>stroke is %1 px long; draw a line of at least %2 px</source>
        <translation>le trait mesure %1 px ; tracez une ligne d’au moins %2 px</translation>
    </message>
    <message>
        <source>the stroke&apos;s camera has a non-finite value</source>
        <translation>la caméra du trait a une valeur non finie</translation>
    </message>
    <message>
        <source>the stroke&apos;s camera eye and target are the same point</source>
        <translation>l’œil et la cible de la caméra du trait sont le même point</translation>
    </message>
    <message>
        <source>the stroke&apos;s camera field of view must be between 0.1 and 179 degrees</source>
        <translation>le champ de vision de la caméra du trait doit être compris entre 0,1 et 179 degrés</translation>
    </message>
    <message>
        <source>the stroke&apos;s viewport must be at least 1 x 1 pixels</source>
        <translation>la vue du trait doit mesurer au moins 1 × 1 pixel</translation>
    </message>
    <message>
        <source>unknown body line &apos;%1&apos; for this character; use auto or an id from &apos;linea-cli chains&apos;</source>
        <translation>ligne du corps « %1 » inconnue pour ce personnage ; utilisez auto ou un identifiant de « linea-cli chains »</translation>
    </message>
    <message>
        <source>the character has no body lines</source>
        <translation>le personnage n’a aucune ligne du corps</translation>
    </message>
    <message>
        <source>no body line keeps enough free bones for this secondary stroke</source>
        <translation>aucune ligne du corps ne garde assez d’os libres pour ce trait secondaire</translation>
    </message>
    <message>
        <source>the starting pose does not match the character</source>
        <translation>la pose de départ ne correspond pas au personnage</translation>
    </message>
    <message>
        <source>the solver needs a skeleton and a fitted stroke</source>
        <translation>le solveur a besoin d’un squelette et d’un trait ajusté</translation>
    </message>
    <message>
        <source>a body line's tip does not ride with the joint it ends at</source>
        <translation>le bout d’une ligne du corps ne suit pas l’articulation où elle finit</translation>
    </message>
    <message>
        <source>the body line has no bone</source>
        <translation>la ligne du corps n’a aucun os</translation>
    </message>
    <message>
        <source>the body line has %1 joints; the solver takes at most %2</source>
        <translation>la ligne du corps a %1 articulations ; le solveur en accepte au plus %2</translation>
    </message>
    <message>
        <source>the starting pose does not match the skeleton</source>
        <translation>la pose de départ ne correspond pas au squelette</translation>
    </message>
    <message>
        <source>the stroke is too short to solve for</source>
        <translation>le trait est trop court pour être résolu</translation>
    </message>
    <message>
        <source>the body line names a joint the skeleton does not have</source>
        <translation>la ligne du corps nomme une articulation absente du squelette</translation>
    </message>
    <message>
        <source>the body line is not a chain of parent and child joints</source>
        <translation>la ligne du corps n’est pas une chaîne d’articulations parent et enfant</translation>
    </message>
    <message>
        <source>every bone of the body line has zero length</source>
        <translation>tous les os de la ligne du corps sont de longueur nulle</translation>
    </message>
    <message>
        <source>no bone of this body line is free to move</source>
        <translation>aucun os de cette ligne du corps n’est libre de bouger</translation>
    </message>
    <message>
        <source>the stroke is too far from the character to pose it: draw over or near the body</source>
        <translation>le trait est trop loin du personnage pour le poser : dessinez sur le corps ou tout près</translation>
    </message>
    <message>
        <source>%1.strokes[%2]: %3</source>
        <translation>%1.strokes[%2] : %3</translation>
    </message>
    <message>
        <source>%1: the pose has a non-finite value</source>
        <translation>%1 : la pose a une valeur non finie</translation>
    </message>
    <message>
        <source>frame %1 is outside the sequence (0 to %2); lengthen the sequence first</source>
        <translation>l’image %1 est hors de la séquence (0 à %2) ; allongez d’abord la séquence</translation>
    </message>
    <message>
        <source>frame %1 already has a keyframe; pick a free frame</source>
        <translation>l’image %1 a déjà une clé ; choisissez une image libre</translation>
    </message>
    <message>
        <source>fps must be between 1 and 1000</source>
        <translation>la cadence doit être comprise entre 1 et 1000 images/s</translation>
    </message>
    <message>
        <source>the sequence length must be between 1 and 1000000 frames</source>
        <translation>la durée de la séquence doit être comprise entre 1 et 1 000 000 images</translation>
    </message>
    <message>
        <source>the keyframe at frame %1 would fall outside a sequence of %2 frames; move or remove it first</source>
        <translation>la clé de l’image %1 tomberait hors d’une séquence de %2 images ; déplacez-la ou supprimez-la d’abord</translation>
    </message>
    <message>
        <source>keyframes must be sorted with unique frames (frame %1 follows frame %2)</source>
        <translation>les clés doivent être triées, une seule par image (l’image %1 suit l’image %2)</translation>
    </message>
    <message>
        <source>keyframe %1: %2</source>
        <translation>clé %1 : %2</translation>
    </message>
    <message>
        <source>there is no keyframe at frame %1; add one first</source>
        <translation>il n’y a pas de clé à l’image %1 ; ajoutez-en une d’abord</translation>
    </message>
    <message>
        <source>there is no keyframe at frame %1</source>
        <translation>il n’y a pas de clé à l’image %1</translation>
    </message>
    <message>
        <source>no keyframe number %1</source>
        <translation>pas de clé numéro %1</translation>
    </message>
    <message>
        <source>the keyframe at frame %1 has no stroke to remove</source>
        <translation>la clé de l’image %1 n’a aucun trait à retirer</translation>
    </message>
    <message>
        <source>the pose names a joint the character does not have: %1</source>
        <translation>la pose nomme une articulation absente du personnage : %1</translation>
    </message>
    <message>
        <source>the pose names joints the character does not have: %1</source>
        <translation>la pose nomme des articulations absentes du personnage : %1</translation>
    </message>
    <message>
        <source>%1: format: missing; this is not a Linea project</source>
        <translation>%1 : format absent ; ce n’est pas un projet Linea</translation>
    </message>
    <message>
        <source>%1: format: expected &quot;linea-project&quot;, got %2; this is not a Linea project</source>
        <translation>%1 : format « linea-project » attendu, %2 trouvé ; ce n’est pas un projet Linea</translation>
    </message>
    <message>
        <source>%1: version %2 is newer than this Linea understands (%3); update Linea</source>
        <translation>%1 : la version %2 est plus récente que celle que ce Linea comprend (%3) ; mettez Linea à jour</translation>
    </message>
    <message>
        <source>%1: not saved: %2</source>
        <translation>%1 : non enregistré : %2</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1 : impossible d’ouvrir : %2</translation>
    </message>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1 : impossible de lire : %2</translation>
    </message>
    <message>
        <source>%1: cannot save over a folder: %2</source>
        <translation>%1 : impossible d’enregistrer à la place d’un dossier : %2</translation>
    </message>
    <message>
        <source>%1: cannot save: %2: %3</source>
        <translation>%1 : impossible d’enregistrer : %2 : %3</translation>
    </message>
    <message>
        <source>cannot copy the old file&apos;s permissions</source>
        <translation>impossible de reprendre les permissions de l’ancien fichier</translation>
    </message>
    <message>
        <source>cannot write</source>
        <translation>impossible d’écrire</translation>
    </message>
    <message>
        <source>cannot flush to disk</source>
        <translation>impossible de vider sur le disque</translation>
    </message>
    <message>
        <source>cannot close</source>
        <translation>impossible de fermer</translation>
    </message>
    <message>
        <source>cannot replace the file</source>
        <translation>impossible de remplacer le fichier</translation>
    </message>
    <message>
        <source>cannot create a file in %1</source>
        <translation>impossible de créer un fichier dans %1</translation>
    </message>
    <message>
        <source>No such file or directory</source>
        <translation>aucun fichier ou dossier de ce nom</translation>
    </message>
    <message>
        <source>Permission denied</source>
        <translation>permission refusée</translation>
    </message>
    <message>
        <source>Is a directory</source>
        <translation>c’est un dossier</translation>
    </message>
    <message>
        <source>Not a directory</source>
        <translation>ce n’est pas un dossier</translation>
    </message>
    <message>
        <source>No space left on device</source>
        <translation>plus de place sur le périphérique</translation>
    </message>
    <message>
        <source>Read-only file system</source>
        <translation>système de fichiers en lecture seule</translation>
    </message>
    <message>
        <source>Disk quota exceeded</source>
        <translation>quota de disque dépassé</translation>
    </message>
    <message>
        <source>File name too long</source>
        <translation>nom de fichier trop long</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: no such file</source>
        <translation>impossible d’ouvrir « %1 » : ce fichier n’existe pas</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: it is a directory, not a rig file</source>
        <translation>impossible d’ouvrir « %1 » : c’est un dossier, pas un fichier de personnage</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: permission denied or unreadable</source>
        <translation>impossible d’ouvrir « %1 » : permission refusée ou fichier illisible</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: the file is empty</source>
        <translation>impossible d’importer « %1 » : le fichier est vide</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: cancelled</source>
        <translation>impossible d’importer « %1 » : annulé</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: no data</source>
        <translation>impossible d’importer « %1 » : aucune donnée</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: cannot start the import program %2 (%3); it is installed beside Linea, or named by LINEA_IMPORT</source>
        <translation>impossible d’importer « %1 » : le programme d’import %2 ne démarre pas (%3) ; il est installé à côté de Linea, ou désigné par LINEA_IMPORT</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: the import program&apos;s answer was cut short or malformed</source>
        <translation>impossible d’importer « %1 » : la réponse du programme d’import est tronquée ou mal formée</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: its nodes nest more than %2 deep; Linea poses chains of up to %3 joints</source>
        <translation>impossible d’importer « %1 » : ses nœuds s’imbriquent sur plus de %2 niveaux ; Linea pose des chaînes de %3 articulations au plus</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: it has %2 joints; Linea poses rigs of up to %3</source>
        <translation>impossible d’importer « %1 » : il a %2 articulations ; Linea pose des rigs de %3 articulations au plus</translation>
    </message>
    <message>
        <source>the skeleton has %1 joints; Linea poses rigs of up to %2</source>
        <translation>le squelette a %1 articulations ; Linea pose des rigs de %2 articulations au plus</translation>
    </message>
    <message>
        <source>joint %1 is more than %2 joints below its root; Linea poses chains of up to that</source>
        <translation>l’articulation %1 est à plus de %2 articulations sous sa racine ; Linea pose des chaînes de cette longueur au plus</translation>
    </message>
    <message>
        <source>stroke has %1 points; Linea takes strokes of up to %2</source>
        <translation>le trait a %1 points ; Linea prend des traits de %2 points au plus</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: Assimp was still reading it after %2 and was stopped; the file is damaged or too large for %3</source>
        <translation>impossible d’importer « %1 » : Assimp le lisait encore après %2 et a été arrêté ; le fichier est abîmé ou trop gros pour %3</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: Assimp crashed reading it (%2); the file is damaged or uses something %3 cannot read. Nothing else was changed</source>
        <translation>impossible d’importer « %1 » : Assimp a planté en le lisant (%2) ; le fichier est abîmé ou utilise quelque chose que %3 ne sait pas lire. Rien d’autre n’a changé</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no skeleton: no mesh has bones and no node hierarchy holds joints; Linea needs a rigged character (BVH, FBX, glTF, Collada, .x)</source>
        <translation>« %1 » n’a pas de squelette : aucun maillage n’a d’os et aucune hiérarchie de nœuds ne contient d’articulations ; Linea a besoin d’un personnage riggé (BVH, FBX, glTF, Collada, .x)</translation>
    </message>
    <message>
        <source>%1: the skeleton has no bones to pose (a single joint)</source>
        <translation>%1 : le squelette n’a aucun os à poser (une seule articulation)</translation>
    </message>
    <message>
        <source>unknown built-in character &apos;%1&apos; (the built-in one is %2)</source>
        <translation>personnage intégré « %1 » inconnu (le personnage intégré est %2)</translation>
    </message>
    <message>
        <source>the character spec is empty; give builtin:mannequin or a rig file</source>
        <translation>le personnage n’est pas indiqué ; donnez builtin:mannequin ou un fichier de personnage</translation>
    </message>
    <message>
        <source>cannot import &apos;%1&apos;: %2</source>
        <translation>impossible d’importer « %1 » : %2</translation>
    </message>
    <message>
        <source>a pin needs a joint and a finite position</source>
        <translation>une épingle demande une articulation et une position finie</translation>
    </message>
    <message>
        <source>the keyframe at frame %1 has no pin on %2</source>
        <translation>la clé à l’image %1 n’a pas d’épingle sur %2</translation>
    </message>
    <message>
        <source>the pose does not fit this character (%1 joints for its %2); copy a pose of this character</source>
        <translation>la pose ne convient pas à ce personnage (%1 articulations pour ses %2) ; copiez une pose de ce personnage</translation>
    </message>
    <message>
        <source>no keys on both sides of frame %1 to break down between; add a key before and after it</source>
        <translation>pas de clés de part et d’autre de l’image %1 entre lesquelles placer une pose intermédiaire ; ajoutez une clé avant et après elle</translation>
    </message>
    <message>
        <source>no keys on both sides of frame %1 to break down between; add a key before it</source>
        <translation>pas de clés de part et d’autre de l’image %1 entre lesquelles placer une pose intermédiaire ; ajoutez une clé avant elle</translation>
    </message>
    <message>
        <source>no keys on both sides of frame %1 to break down between; add a key after it</source>
        <translation>pas de clés de part et d’autre de l’image %1 entre lesquelles placer une pose intermédiaire ; ajoutez une clé après elle</translation>
    </message>
    <message>
        <source>the breakdown&apos;s favour must be between 0 and 100 %</source>
        <translation>le dosage de la pose intermédiaire doit être compris entre 0 et 100 %</translation>
    </message>
</context>
<context>
    <name>DuplicateKeyframeCommand</name>
    <message>
        <source>Duplicate Keyframe to Frame %1</source>
        <translation>Dupliquer la clé vers l’image %1</translation>
    </message>
</context>
<context>
    <name>ImportProgress</name>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Annulation…</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>Importation de %1…</translation>
    </message>
    <message>
        <source>Linea</source>
        <translation>Linea</translation>
    </message>
</context>
<context>
    <name>Interpolation</name>
    <message>
        <source>Linear</source>
        <translation>Linéaire</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Palier</translation>
    </message>
    <message>
        <source>Smooth</source>
        <translation>Lisse</translation>
    </message>
    <message>
        <source>Ease In</source>
        <translation>Départ lent</translation>
    </message>
    <message>
        <source>Ease Out</source>
        <translation>Arrivée lente</translation>
    </message>
    <message>
        <source>Ease In-Out</source>
        <translation>Départ et arrivée lents</translation>
    </message>
    <message>
        <source>Constant speed to the next key</source>
        <translation>Vitesse constante jusqu’à la clé suivante</translation>
    </message>
    <message>
        <source>Hold this pose until the next key</source>
        <translation>Garder cette pose jusqu’à la clé suivante</translation>
    </message>
    <message>
        <source>Start slowly from this key, then speed up</source>
        <translation>Partir lentement de cette clé, puis accélérer</translation>
    </message>
    <message>
        <source>Slow down into the next key</source>
        <translation>Ralentir en arrivant à la clé suivante</translation>
    </message>
    <message>
        <source>Start slowly and slow down into the next key</source>
        <translation>Partir lentement et ralentir en arrivant à la clé suivante</translation>
    </message>
    <message>
        <source>A smooth curve through the neighbouring keys</source>
        <translation>Une courbe lisse passant par les clés voisines</translation>
    </message>
</context>
<context>
    <name>MoveKeyframesCommand</name>
    <message numerus="yes">
        <source>Move %n Keyframe(s)</source>
        <translation>
            <numerusform>Déplacer %n clé</numerusform>
            <numerusform>Déplacer %n clés</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>PinJointCommand</name>
    <message>
        <source>Pin %1</source>
        <translation>Épingler %1</translation>
    </message>
    <message>
        <source>Unpin %1</source>
        <translation>Désépingler %1</translation>
    </message>
</context>
<context>
    <name>RemoveKeyframesCommand</name>
    <message numerus="yes">
        <source>Remove %n Keyframe(s)</source>
        <translation>
            <numerusform>Supprimer %n clé</numerusform>
            <numerusform>Supprimer %n clés</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RemoveLastStrokeCommand</name>
    <message>
        <source>Remove Last Stroke</source>
        <translation>Retirer le dernier trait</translation>
    </message>
</context>
<context>
    <name>SetFloorCommand</name>
    <message>
        <source>Floor Limits the Pose</source>
        <translation>Le sol limite la pose</translation>
    </message>
    <message>
        <source>No Floor Limit</source>
        <translation>Pas de limite au sol</translation>
    </message>
</context>
<context>
    <name>SetFpsCommand</name>
    <message>
        <source>Set Frame Rate to %1 fps</source>
        <translation>Régler la cadence à %1 i/s</translation>
    </message>
</context>
<context>
    <name>SetInterpolationCommand</name>
    <message>
        <source>Set Interpolation to %1</source>
        <translation>Régler l’interpolation sur %1</translation>
    </message>
</context>
<context>
    <name>SetReferenceImageCommand</name>
    <message>
        <source>Set Reference Image</source>
        <translation>Définir l’image de référence</translation>
    </message>
    <message>
        <source>Remove Reference Image</source>
        <translation>Retirer l’image de référence</translation>
    </message>
</context>
<context>
    <name>SetShotCameraCommand</name>
    <message>
        <source>Set Shot Camera</source>
        <translation>Définir la caméra du plan</translation>
    </message>
    <message>
        <source>Clear Shot Camera</source>
        <translation>Retirer la caméra du plan</translation>
    </message>
</context>
<context>
    <name>SetSequenceLengthCommand</name>
    <message numerus="yes">
        <source>Set Length to %n Frame(s)</source>
        <translation>
            <numerusform>Régler la durée à %n image</numerusform>
            <numerusform>Régler la durée à %n images</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::Actions</name>
    <message>
        <source>Shot Ca&amp;mera</source>
        <translation>Caméra du p&amp;lan</translation>
    </message>
    <message>
        <source>Shot</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Back to the shot camera, the view the shot is seen from (0)</source>
        <translation>Revenir à la caméra du plan, la vue d’où le plan est vu (0)</translation>
    </message>
    <message>
        <source>Set Shot &amp;Camera</source>
        <translation>Définir la &amp;caméra du plan</translation>
    </message>
    <message>
        <source>Make the current view the shot camera: turn the view for depth and come back to it with 0 (Ctrl+0)</source>
        <translation>Faire de la vue actuelle la caméra du plan : tournez la vue pour la profondeur et revenez-y avec 0 (Ctrl+0)</translation>
    </message>
    <message>
        <source>Clear Shot Camera</source>
        <translation>Retirer la caméra du plan</translation>
    </message>
    <message>
        <source>&amp;Play From Shot Camera</source>
        <translation>&amp;Lire depuis la caméra du plan</translation>
    </message>
    <message>
        <source>Starting playback moves the view to the shot camera</source>
        <translation>Lancer la lecture ramène la vue à la caméra du plan</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nouveau</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Enregistrer &amp;sous…</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Fermer</translation>
    </message>
    <message>
        <source>&amp;Export Animation…</source>
        <translation>E&amp;xporter l’animation…</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Préférences…</translation>
    </message>
    <message>
        <source>&amp;Frame Character</source>
        <translation>&amp;Cadrer le personnage</translation>
    </message>
    <message>
        <source>Follo&amp;w Character</source>
        <translation>S&amp;uivre le personnage</translation>
    </message>
    <message>
        <source>Keep the character in view while playing or scrubbing: the view moves with its root (Shift+F)</source>
        <translation>Garder le personnage dans la vue pendant la lecture ou le défilement : la vue suit sa racine (Maj+F)</translation>
    </message>
    <message>
        <source>&amp;Import Character…</source>
        <translation>&amp;Importer un personnage…</translation>
    </message>
    <message>
        <source>Secondary &amp;Line</source>
        <translation>&amp;Ligne secondaire</translation>
    </message>
    <message>
        <source>Secondary</source>
        <translation>Secondaire</translation>
    </message>
    <message>
        <source>Draw secondary lines (arms, legs) that keep the spine and root (S, or Shift + drag)</source>
        <translation>Tracer des lignes secondaires (bras, jambes) qui gardent la colonne et la racine (S, ou Maj + glisser)</translation>
    </message>
    <message>
        <source>F&amp;ront</source>
        <translation>&amp;Face</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>&amp;Profil</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Dos</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>De&amp;ssus</translation>
    </message>
    <message>
        <source>Three-&amp;Quarter</source>
        <translation>&amp;Trois-quarts</translation>
    </message>
    <message>
        <source>Remove &amp;Last Stroke</source>
        <translation>Retirer le &amp;dernier trait</translation>
    </message>
    <message>
        <source>&amp;Insert Keyframe</source>
        <translation>&amp;Insérer une clé</translation>
    </message>
    <message>
        <source>&amp;Delete Keyframes</source>
        <translation>&amp;Supprimer les clés</translation>
    </message>
    <message>
        <source>D&amp;uplicate Keyframe</source>
        <translation>D&amp;upliquer la clé</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Lecture</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>Play / pause (Space)</source>
        <translation>Lecture / pause (Espace)</translation>
    </message>
    <message>
        <source>&amp;Loop</source>
        <translation>&amp;Boucle</translation>
    </message>
    <message>
        <source>&amp;First Frame</source>
        <translation>&amp;Première image</translation>
    </message>
    <message>
        <source>La&amp;st Frame</source>
        <translation>Dernière &amp;image</translation>
    </message>
    <message>
        <source>P&amp;revious Frame</source>
        <translation>Image p&amp;récédente</translation>
    </message>
    <message>
        <source>&amp;Next Frame</source>
        <translation>Image &amp;suivante</translation>
    </message>
    <message>
        <source>Previous &amp;Keyframe</source>
        <translation>&amp;Clé précédente</translation>
    </message>
    <message>
        <source>Next K&amp;eyframe</source>
        <translation>Clé suiva&amp;nte</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts…</source>
        <translation>&amp;Raccourcis clavier…</translation>
    </message>
    <message>
        <source>Linea &amp;Documentation</source>
        <translation>&amp;Documentation de Linea</translation>
    </message>
    <message>
        <source>&amp;About Linea</source>
        <translation>À &amp;propos de Linea</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>À propos de &amp;Qt</translation>
    </message>
    <message>
        <source>Show &amp;Line of Action</source>
        <translation>Afficher la &amp;ligne d’action</translation>
    </message>
    <message>
        <source>Show Stroke &amp;History</source>
        <translation>Afficher l’&amp;historique des traits</translation>
    </message>
    <message>
        <source>&amp;Onion Skin</source>
        <translation>Pelure d’&amp;oignon</translation>
    </message>
    <message>
        <source>Load &amp;Reference Image…</source>
        <translation>Charger une image de &amp;référence…</translation>
    </message>
    <message>
        <source>Load Reference Image for This &amp;Frame…</source>
        <translation>Charger une image de référence pour cette &amp;image…</translation>
    </message>
    <message>
        <source>Reference Image &amp;Opacity…</source>
        <translation>&amp;Opacité de l’image de référence…</translation>
    </message>
    <message>
        <source>Remove Reference Image</source>
        <translation>Retirer l’image de référence</translation>
    </message>
    <message>
        <source>Floor &amp;Limits the Pose</source>
        <translation>Le sol &amp;limite la pose</translation>
    </message>
    <message>
        <source>No joint goes below the floor when a stroke is solved; turn it off for a character on a ledge or a rig that does not stand (Ctrl+G)</source>
        <translation>Aucune articulation ne passe sous le sol quand un trait est résolu ; désactivez-le pour un personnage sur un rebord ou un squelette qui ne se tient pas debout (Ctrl+G)</translation>
    </message>
    <message>
        <source>&amp;Pin Joint Under Cursor</source>
        <translation>É&amp;pingler l’articulation sous le curseur</translation>
    </message>
    <message>
        <source>Pin or unpin the joint under the cursor on this keyframe: the next strokes hold it where it is (P, or Ctrl + click the joint)</source>
        <translation>Épingler ou désépingler l’articulation sous le curseur sur cette clé : les traits suivants la gardent où elle est (P, ou Ctrl + clic sur l’articulation)</translation>
    </message>
    <message>
        <source>&amp;Copy Pose</source>
        <translation>&amp;Copier la pose</translation>
    </message>
    <message>
        <source>Copy the pose of the current frame (Ctrl+C)</source>
        <translation>Copier la pose de l’image courante (Ctrl+C)</translation>
    </message>
    <message>
        <source>P&amp;aste Pose</source>
        <translation>Co&amp;ller la pose</translation>
    </message>
    <message>
        <source>Put the copied pose on the current frame, adding a keyframe there if it has none (Ctrl+V)</source>
        <translation>Mettre la pose copiée sur l’image courante, en y ajoutant une clé s’il n’y en a pas (Ctrl+V)</translation>
    </message>
    <message>
        <source>Paste &amp;Mirrored</source>
        <translation>Coller en &amp;miroir</translation>
    </message>
    <message>
        <source>Put the copied pose on the current frame with left and right swapped, as half a walk cycle later (Ctrl+Shift+V)</source>
        <translation>Mettre la pose copiée sur l’image courante, gauche et droite échangées, comme une demi-foulée plus tard (Ctrl+Maj+V)</translation>
    </message>
    <message>
        <source>Mirror P&amp;ose</source>
        <translation>Pose en mi&amp;roir</translation>
    </message>
    <message>
        <source>Swap left and right in the current frame&apos;s pose, in the character&apos;s own left-right plane (M)</source>
        <translation>Échanger gauche et droite dans la pose de l’image courante, par rapport au plan médian du personnage (M)</translation>
    </message>
    <message>
        <source>Insert &amp;Breakdown…</source>
        <translation>Insérer une pose &amp;intermédiaire…</translation>
    </message>
    <message>
        <source>Add a key between the keys before and after the current frame, favouring one of them (B; Alt+1, Alt+2, Alt+3 for 25, 50, 75 %)</source>
        <translation>Ajouter une clé entre les clés qui précèdent et suivent l’image courante, plus proche de l’une d’elles (B ; Alt+1, Alt+2, Alt+3 pour 25, 50, 75 %)</translation>
    </message>
    <message>
        <source>Breakdown %1 %</source>
        <extracomment>%1 is a percentage (25, 50 or 75): how far the breakdown&apos;s pose goes towards the next key</extracomment>
        <translation>Pose intermédiaire à %1 %</translation>
    </message>
    <message>
        <source>Mar&amp;k as Breakdown</source>
        <translation>&amp;Marquer comme pose intermédiaire</translation>
    </message>
    <message>
        <source>Mark the current frame&apos;s key as a breakdown, or as a key again: only how the timeline shows it changes (Shift+B)</source>
        <translation>Marquer la clé de l’image courante comme pose intermédiaire, ou de nouveau comme clé : seul son affichage dans la chronologie change (Maj+B)</translation>
    </message>
</context>
<context>
    <name>linea::BodyLinePanel</name>
    <message>
        <source>Body Lines</source>
        <translation>Lignes du corps</translation>
    </message>
    <message>
        <source>Auto</source>
        <translation>Auto</translation>
    </message>
    <message>
        <source>The solver picks the body line closest to the stroke</source>
        <translation>Le solveur choisit la ligne du corps la plus proche du trait</translation>
    </message>
    <message>
        <source>%1: poses this limb alone, from its first joint out; the rest of the body stays. Auto takes it when a stroke starts at that joint.</source>
        <translation>%1 : pose ce membre seul, depuis sa première articulation ; le reste du corps ne bouge pas. Auto le prend quand un trait part de cette articulation.</translation>
    </message>
    <message>
        <source>The last stroke of this keyframe used this line</source>
        <translation>Le dernier trait de cette clé a utilisé cette ligne</translation>
    </message>
    <message>
        <source>&amp;Lock the picked line</source>
        <translation>&amp;Verrouiller la ligne choisie</translation>
    </message>
    <message>
        <source>Off: a line picked here poses the next stroke only, then Auto picks again. On: the picked line poses every stroke until you pick another.</source>
        <translation>Désactivé : une ligne choisie ici pose le trait suivant seulement, puis Auto choisit de nouveau. Activé : la ligne choisie pose chaque trait jusqu’à ce que vous en choisissiez une autre.</translation>
    </message>
</context>
<context>
    <name>linea::BreakdownDialog</name>
    <message>
        <source>Insert Breakdown</source>
        <translation>Insérer une pose intermédiaire</translation>
    </message>
    <message>
        <source>A breakdown on frame %1, between the keys on frames %2 and %3. 0 % is the pose of frame %2, 100 % that of frame %3.</source>
        <translation>Une pose intermédiaire sur l’image %1, entre les clés des images %2 et %3. 0 % donne la pose de l’image %2, 100 % celle de l’image %3.</translation>
    </message>
    <message>
        <source>Frame %1</source>
        <translation>Image %1</translation>
    </message>
    <message>
        <source>&amp;Favour:</source>
        <translation>&amp;Dosage :</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
</context>
<context>
    <name>linea::Document</name>
    <message>
        <source>There is no character to pose.</source>
        <translation>Il n’y a aucun personnage à poser.</translation>
    </message>
    <message>
        <source>Select a keyframe first.</source>
        <translation>Sélectionnez d’abord une clé.</translation>
    </message>
    <message>
        <source>The character could not be changed.</source>
        <translation>Le personnage n’a pas pu être changé.</translation>
    </message>
    <message>
        <source>The character has no joint %1.</source>
        <translation>Le personnage n’a pas d’articulation %1.</translation>
    </message>
    <message>
        <source>Paste Mirrored Pose on Frame %1</source>
        <translation>Coller la pose en miroir sur l’image %1</translation>
    </message>
    <message>
        <source>Paste Pose on Frame %1</source>
        <translation>Coller la pose sur l’image %1</translation>
    </message>
    <message>
        <source>Mirror Pose on Frame %1</source>
        <translation>Pose en miroir sur l’image %1</translation>
    </message>
    <message>
        <source>Insert %1 % Breakdown on Frame %2</source>
        <extracomment>%1 is the favour in percent (how far towards the next key), %2 the frame</extracomment>
        <translation>Insérer une pose intermédiaire à %1 % sur l’image %2</translation>
    </message>
    <message>
        <source>Mark Frame %1 as Breakdown</source>
        <translation>Marquer l’image %1 comme pose intermédiaire</translation>
    </message>
    <message>
        <source>Mark Frame %1 as Key</source>
        <translation>Marquer l’image %1 comme clé</translation>
    </message>
</context>
<context>
    <name>linea::ExportDialog</name>
    <message>
        <source>Export Animation</source>
        <translation>Exporter l’animation</translation>
    </message>
    <message>
        <source>BVH motion (*.bvh)</source>
        <translation>Mouvement BVH (*.bvh)</translation>
    </message>
    <message>
        <source>FBX binary 7.4 (*.fbx)</source>
        <translation>FBX binaire 7.4 (*.fbx)</translation>
    </message>
    <message>
        <source>glTF binary (*.glb)</source>
        <translation>glTF binaire (*.glb)</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Parcourir…</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> i/s</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exporter</translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation>&amp;Format :</translation>
    </message>
    <message>
        <source>F&amp;ile:</source>
        <translation>F&amp;ichier :</translation>
    </message>
    <message>
        <source>F&amp;irst frame:</source>
        <translation>&amp;Première image :</translation>
    </message>
    <message>
        <source>&amp;Last frame:</source>
        <translation>&amp;Dernière image :</translation>
    </message>
    <message>
        <source>Frame &amp;rate:</source>
        <translation>&amp;Cadence :</translation>
    </message>
    <message>
        <source>Export Failed</source>
        <translation>Échec de l’exportation</translation>
    </message>
    <message>
        <source>There is no character to export.</source>
        <translation>Il n’y a aucun personnage à exporter.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Exportation de %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message numerus="yes">
        <source>Exported %1: %n frame(s) at %2 fps, %3</source>
        <translation>
            <numerusform>Exporté %1 : %n image à %2 i/s, %3</numerusform>
            <numerusform>Exporté %1 : %n images à %2 i/s, %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… et %n autre</numerusform>
            <numerusform>… et %n autres</numerusform>
        </translation>
    </message>
    <message>
        <source>Joints Renamed</source>
        <translation>Articulations renommées</translation>
    </message>
    <message>
        <source>Maya / MotionBuilder (cm)</source>
        <translation>Maya / MotionBuilder (cm)</translation>
    </message>
    <message>
        <source>Blender (m)</source>
        <translation>Blender (m)</translation>
    </message>
    <message>
        <source>Keep the rig&apos;s units</source>
        <translation>Garder les unités du squelette</translation>
    </message>
    <message>
        <source>The unit of the numbers in the file. Maya and MotionBuilder work in centimetres, Blender in metres; a BVH file does not say which it uses.</source>
        <translation>L’unité des nombres du fichier. Maya et MotionBuilder travaillent en centimètres, Blender en mètres ; un fichier BVH ne dit pas laquelle il utilise.</translation>
    </message>
    <message>
        <source>&amp;Preset:</source>
        <translation>&amp;Préréglage :</translation>
    </message>
    <message>
        <source>Units:</source>
        <translation>Unités :</translation>
    </message>
    <message>
        <source>1 unit = 1 unit of %1 (its file does not say which)</source>
        <translation>1 unité = 1 unité de %1 (son fichier ne dit pas laquelle)</translation>
    </message>
    <message>
        <source>1 unit = 1 cm</source>
        <translation>1 unité = 1 cm</translation>
    </message>
    <message>
        <source>1 unit = 1 m (glTF is always in metres)</source>
        <translation>1 unité = 1 m (le glTF est toujours en mètres)</translation>
    </message>
    <message>
        <source>1 unit = 1 m</source>
        <translation>1 unité = 1 m</translation>
    </message>
    <message>
        <source>1 unit = %1 cm</source>
        <translation>1 unité = %1 cm</translation>
    </message>
    <message numerus="yes">
        <source>BVH readers (Maya&apos;s among them) take joint names of letters, digits and _ only, so the file names %n joint(s) differently:</source>
        <translation>
            <numerusform>Les lecteurs BVH (dont ceux de Maya) n’acceptent que des noms d’articulation faits de lettres, de chiffres et de _ : le fichier nomme donc %n articulation autrement :</numerusform>
            <numerusform>Les lecteurs BVH (dont ceux de Maya) n’acceptent que des noms d’articulation faits de lettres, de chiffres et de _ : le fichier nomme donc %n articulations autrement :</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::FileController</name>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>Linea</source>
        <translation>Linea</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <source>%1 has unsaved changes. Do you want to save them?</source>
        <translation>%1 contient des modifications non enregistrées. Voulez-vous les enregistrer ?</translation>
    </message>
    <message>
        <source>Linea projects (*.linea)</source>
        <translation>Projets Linea (*.linea)</translation>
    </message>
    <message>
        <source>untitled.linea</source>
        <translation>sans-titre.linea</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Ouvrir un projet</translation>
    </message>
    <message>
        <source>an untitled project</source>
        <translation>un projet sans titre</translation>
    </message>
    <message>
        <source>Recover Unsaved Work</source>
        <translation>Récupérer le travail non enregistré</translation>
    </message>
    <message>
        <source>Linea did not close normally. Changes to %1 were autosaved on %2.</source>
        <translation>Linea ne s’est pas fermé normalement. Les modifications de %1 ont été enregistrées automatiquement le %2.</translation>
    </message>
    <message>
        <source>Recover them? If you discard them they are lost.</source>
        <translation>Les récupérer ? Si vous les abandonnez, elles seront perdues.</translation>
    </message>
    <message>
        <source>&amp;Recover</source>
        <translation>&amp;Récupérer</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>&amp;Abandonner</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
</context>
<context>
    <name>linea::ImportCharacterDialog</name>
    <message>
        <source>Import Character</source>
        <translation>Importer un personnage</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>Fichier : %1</translation>
    </message>
    <message>
        <source>This file cannot be used as a character:
%1</source>
        <translation>Ce fichier ne peut pas servir de personnage :
%1</translation>
    </message>
    <message>
        <source>Root</source>
        <translation>Racine</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(aucune)</translation>
    </message>
    <message numerus="yes">
        <source>Rides with it: %1 and %n more</source>
        <translation>
            <numerusform>Suit rigidement : %1 et %n autre</numerusform>
            <numerusform>Suit rigidement : %1 et %n autres</numerusform>
        </translation>
    </message>
    <message>
        <source>Rides with it: %1</source>
        <translation>Suit rigidement : %1</translation>
    </message>
    <message>
        <source>Choose a joint for %1.</source>
        <translation>Choisissez une articulation pour %1.</translation>
    </message>
    <message numerus="yes">
        <source>%n joints; a humanoid: the ten body lines of the paper.</source>
        <translation>
            <numerusform>%n articulation ; un humanoïde : les dix lignes du corps de l’article.</numerusform>
            <numerusform>%n articulations ; un humanoïde : les dix lignes du corps de l’article.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n joints; not a humanoid: strokes pose its leaf-to-leaf lines. Choose the root and the five extremities to pose it as a humanoid.</source>
        <translation>
            <numerusform>%n articulation ; pas un humanoïde : les traits posent ses lignes de feuille à feuille. Choisissez la racine et les cinq extrémités pour le poser comme un humanoïde.</numerusform>
            <numerusform>%n articulations ; pas un humanoïde : les traits posent ses lignes de feuille à feuille. Choisissez la racine et les cinq extrémités pour le poser comme un humanoïde.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n joints; a humanoid with your corrections.</source>
        <translation>
            <numerusform>%n articulation ; un humanoïde avec vos corrections.</numerusform>
            <numerusform>%n articulations ; un humanoïde avec vos corrections.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::MainWindow</name>
    <message>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <source>The floor limits the pose: no stroke takes a joint under it</source>
        <translation>Le sol limite la pose : aucun trait ne fait passer une articulation dessous</translation>
    </message>
    <message>
        <source>The floor no longer limits the pose</source>
        <translation>Le sol ne limite plus la pose</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Ouvrir un fichier &amp;récent</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>No Recent Files</source>
        <translation>Aucun fichier récent</translation>
    </message>
    <message>
        <source>&amp;Clear Menu</source>
        <translation>&amp;Effacer le menu</translation>
    </message>
    <message>
        <source>%1[*] — Linea</source>
        <translation>%1[*] — Linea</translation>
    </message>
    <message>
        <source>Importing characters is not available in this build: %1</source>
        <translation>L’importation de personnages n’est pas disponible dans cette version : %1</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>Barre d’outils principale</translation>
    </message>
    <message>
        <source>Import Character</source>
        <translation>Importer un personnage</translation>
    </message>
    <message>
        <source>Characters (*.bvh *.fbx *.gltf *.glb *.dae *.x);;All files (*)</source>
        <translation>Personnages (*.bvh *.fbx *.gltf *.glb *.dae *.x);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>The strokes of this project do not pose that character, so it was not imported:
%1</source>
        <translation>Les traits de ce projet ne posent pas ce personnage ; il n’a donc pas été importé :
%1</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>Chronologie</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>Historique des annulations</translation>
    </message>
    <message>
        <source>&lt;empty&gt;</source>
        <translation>&lt;vide&gt;</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>Le&amp;cture</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <source>Linea Documentation</source>
        <translation>Documentation de Linea</translation>
    </message>
    <message>
        <source>The documentation is not installed with this copy of Linea: it is README.md and the docs folder of Linea&apos;s source.</source>
        <translation>La documentation n’est pas installée avec cette copie de Linea : c’est README.md et le dossier docs des sources de Linea.</translation>
    </message>
    <message>
        <source>No program could open the documentation. It is here:
%1</source>
        <translation>Aucun programme n’a pu ouvrir la documentation. Elle se trouve ici :
%1</translation>
    </message>
    <message>
        <source>About Linea</source>
        <translation>À propos de Linea</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Linea %1&lt;/h3&gt;&lt;p&gt;Pose a 3D character by sketching lines of action: one stroke sets the whole body, the camera turns to edit depth, keyframes play back and export to BVH, FBX and glTF.&lt;/p&gt;&lt;p&gt;After &lt;i&gt;The Line of Action: an Intuitive Interface for Expressive Character Posing&lt;/i&gt;, M. Guay, M.-P. Cani and R. Ronfard, SIGGRAPH Asia 2013.&lt;/p&gt;&lt;p&gt;Built with Qt %2, Eigen and Assimp.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Linea %1&lt;/h3&gt;&lt;p&gt;Posez un personnage 3D en dessinant des lignes d’action : un trait règle tout le corps, la caméra tourne pour régler la profondeur, les clés se lisent et s’exportent en BVH, FBX et glTF.&lt;/p&gt;&lt;p&gt;D’après &lt;i&gt;The Line of Action: an Intuitive Interface for Expressive Character Posing&lt;/i&gt;, M. Guay, M.-P. Cani et R. Ronfard, SIGGRAPH Asia 2013.&lt;/p&gt;&lt;p&gt;Réalisé avec Qt %2, Eigen et Assimp.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>linea::PoseEdits</name>
    <message>
        <source>frame %1 (new keyframe)</source>
        <translation>l’image %1 (nouvelle clé)</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>l’image %1</translation>
    </message>
    <message>
        <source>There is no character to copy a pose from.</source>
        <translation>Il n’y a pas de personnage dont copier la pose.</translation>
    </message>
    <message numerus="yes">
        <source>Copied the pose of frame %1 (%n joint(s)).</source>
        <translation>
            <numerusform>Pose de l’image %1 copiée (%n articulation).</numerusform>
            <numerusform>Pose de l’image %1 copiée (%n articulations).</numerusform>
        </translation>
    </message>
    <message>
        <source>There is no copied pose to paste: copy one first (Ctrl+C).</source>
        <translation>Aucune pose copiée à coller : copiez-en une d’abord (Ctrl+C).</translation>
    </message>
    <message>
        <source>Pasted the pose of frame %1, mirrored, on %2.</source>
        <translation>Pose de l’image %1 collée en miroir sur %2.</translation>
    </message>
    <message>
        <source>Pasted the pose of frame %1 on %2.</source>
        <translation>Pose de l’image %1 collée sur %2.</translation>
    </message>
    <message numerus="yes">
        <source>Mirrored the pose on %1: %n left-right joint pair(s) swapped.</source>
        <translation>
            <numerusform>Pose en miroir sur %1 : %n paire d’articulations gauche-droite échangée.</numerusform>
            <numerusform>Pose en miroir sur %1 : %n paires d’articulations gauche-droite échangées.</numerusform>
        </translation>
    </message>
    <message>
        <source>Inserted a %1 % breakdown on %2, between frames %3 and %4.</source>
        <extracomment>%1 the favour in percent, %2 the frame, %3 and %4 the frames of the keys before and after it</extracomment>
        <translation>Pose intermédiaire à %1 % insérée sur %2, entre les images %3 et %4.</translation>
    </message>
    <message>
        <source>There is no keyframe on frame %1 to mark.</source>
        <translation>Il n’y a pas de clé sur l’image %1 à marquer.</translation>
    </message>
    <message>
        <source>The key on frame %1 is a breakdown.</source>
        <translation>La clé de l’image %1 est une pose intermédiaire.</translation>
    </message>
    <message>
        <source>The breakdown on frame %1 is a key again.</source>
        <translation>La pose intermédiaire de l’image %1 est de nouveau une clé.</translation>
    </message>
</context>
<context>
    <name>linea::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Préférences</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Désactivé</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Langue :</translation>
    </message>
    <message>
        <source>A new language applies the next time Linea starts.</source>
        <translation>Une nouvelle langue s’applique au prochain démarrage de Linea.</translation>
    </message>
    <message>
        <source>&amp;Autosave every:</source>
        <translation>Enregistrement &amp;automatique toutes les :</translation>
    </message>
    <message>
        <source>Onion Skin</source>
        <translation>Pelure d’oignon</translation>
    </message>
    <message>
        <source>Keyframes &amp;before:</source>
        <translation>Clés &amp;avant :</translation>
    </message>
    <message>
        <source>Keyframes &amp;after:</source>
        <translation>Clés a&amp;près :</translation>
    </message>
    <message>
        <source>&amp;Opacity:</source>
        <translation>&amp;Opacité :</translation>
    </message>
    <message>
        <source>&amp;Show onion skins</source>
        <translation>A&amp;fficher les pelures d’oignon</translation>
    </message>
</context>
<context>
    <name>linea::ShortcutsDialog</name>
    <message>
        <source>Toolbar</source>
        <translation>Barre d’outils</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Fenêtre</translation>
    </message>
    <message>
        <source>Draw a line of action</source>
        <translation>Tracer une ligne d’action</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Glisser avec le bouton gauche</translation>
    </message>
    <message>
        <source>Draw a secondary line</source>
        <translation>Tracer une ligne secondaire</translation>
    </message>
    <message>
        <source>Shift + left drag</source>
        <translation>Maj + glisser avec le bouton gauche</translation>
    </message>
    <message>
        <source>Orbit the camera</source>
        <translation>Tourner la caméra</translation>
    </message>
    <message>
        <source>Right drag, or Alt + left drag</source>
        <translation>Glisser avec le bouton droit, ou Alt + bouton gauche</translation>
    </message>
    <message>
        <source>Pan the camera</source>
        <translation>Déplacer la caméra</translation>
    </message>
    <message>
        <source>Middle drag</source>
        <translation>Glisser avec le bouton du milieu</translation>
    </message>
    <message>
        <source>Zoom the camera</source>
        <translation>Zoomer la caméra</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Molette</translation>
    </message>
    <message>
        <source>Zoom the timeline</source>
        <translation>Zoomer la chronologie</translation>
    </message>
    <message>
        <source>Ctrl + wheel over the timeline</source>
        <translation>Ctrl + molette sur la chronologie</translation>
    </message>
    <message>
        <source>Scroll the timeline</source>
        <translation>Faire défiler la chronologie</translation>
    </message>
    <message>
        <source>Wheel over the timeline</source>
        <translation>Molette sur la chronologie</translation>
    </message>
    <message>
        <source>Retime keys</source>
        <translation>Recaler les clés</translation>
    </message>
    <message>
        <source>Drag keys in the timeline</source>
        <translation>Glisser les clés dans la chronologie</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <source>Search actions, keys or menus</source>
        <translation>Chercher une action, une touche ou un menu</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Touches</translation>
    </message>
    <message>
        <source>Menu</source>
        <translation>Menu</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>Mouse</source>
        <translation>Souris</translation>
    </message>
    <message>
        <source>Pin or unpin a joint</source>
        <translation>Épingler ou désépingler une articulation</translation>
    </message>
    <message>
        <source>Ctrl + click on the joint</source>
        <translation>Ctrl + clic sur l’articulation</translation>
    </message>
</context>
<context>
    <name>linea::ShotCameraActions</name>
    <message>
        <source>This view is the shot camera; press 0 to come back to it.</source>
        <translation>Cette vue est la caméra du plan ; appuyez sur 0 pour y revenir.</translation>
    </message>
</context>
<context>
    <name>linea::SketchCanvas</name>
    <message>
        <source>Pinned %1 where it is on this key</source>
        <translation>%1 épinglée là où elle est sur cette clé</translation>
    </message>
    <message>
        <source>Unpinned %1</source>
        <translation>%1 désépinglée</translation>
    </message>
    <message>
        <source>No joint under the cursor to pin: point at a joint, then Ctrl + click or press P</source>
        <translation>Aucune articulation à épingler sous le curseur : pointez une articulation, puis Ctrl + clic ou appuyez sur P</translation>
    </message>
</context>
<context>
    <name>linea::TimelinePanel</name>
    <message>
        <source> frames</source>
        <translation> images</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> i/s</translation>
    </message>
    <message>
        <source>Length:</source>
        <translation>Durée :</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Cadence :</translation>
    </message>
    <message numerus="yes">
        <source>Frame %1 / 0–%2 (%n frame(s))</source>
        <translation>
            <numerusform>Image %1 / 0–%2 (%n image)</numerusform>
            <numerusform>Image %1 / 0–%2 (%n images)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::TimelineView</name>
    <message>
        <source>There is no keyframe here to delete.</source>
        <translation>Il n’y a pas de clé à supprimer ici.</translation>
    </message>
    <message>
        <source>There is no keyframe here to duplicate.</source>
        <translation>Il n’y a pas de clé à dupliquer ici.</translation>
    </message>
    <message>
        <source>Select a single keyframe to duplicate.</source>
        <translation>Sélectionnez une seule clé à dupliquer.</translation>
    </message>
    <message>
        <source>Select the keyframes whose segments should change.</source>
        <translation>Sélectionnez les clés dont les segments doivent changer.</translation>
    </message>
    <message>
        <source>&amp;Insert Keyframe at Frame %1</source>
        <translation>&amp;Insérer une clé à l’image %1</translation>
    </message>
    <message>
        <source>&amp;Delete Keyframes</source>
        <translation>&amp;Supprimer les clés</translation>
    </message>
    <message>
        <source>D&amp;uplicate Keyframe</source>
        <translation>D&amp;upliquer la clé</translation>
    </message>
    <message>
        <source>Inte&amp;rpolation</source>
        <translation>Inte&amp;rpolation</translation>
    </message>
    <message>
        <source>Left foot planted from frame %1 to %2: it stays where both keys put it</source>
        <translation>Pied gauche planté de l’image %1 à %2 : il reste où les deux clés le posent</translation>
    </message>
    <message>
        <source>Right foot planted from frame %1 to %2: it stays where both keys put it</source>
        <translation>Pied droit planté de l’image %1 à %2 : il reste où les deux clés le posent</translation>
    </message>
    <message>
        <source>Left hand planted from frame %1 to %2: it stays where both keys put it</source>
        <translation>Main gauche plantée de l’image %1 à %2 : elle reste où les deux clés la posent</translation>
    </message>
    <message>
        <source>Right hand planted from frame %1 to %2: it stays where both keys put it</source>
        <translation>Main droite plantée de l’image %1 à %2 : elle reste où les deux clés la posent</translation>
    </message>
    <message>
        <source>Click or drag in the ruler to scrub; drag keys to retime them. Segments: blue smooth, purple ease in / out, green linear, dashed orange step. Small cyan keys are breakdowns.</source>
        <translation>Cliquez ou glissez dans la règle pour parcourir ; glissez les clés pour les recaler. Segments : bleu lisse, violet départ / arrivée lents, vert linéaire, orange pointillé palier. Les petites clés cyan sont des poses intermédiaires.</translation>
    </message>
    <message>
        <source>Breakdown on frame %1: a pose between the keys either side (Edit &gt; Insert Breakdown)</source>
        <translation>Pose intermédiaire sur l’image %1 : une pose entre les clés de part et d’autre (Édition &gt; Insérer une pose intermédiaire)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Pose characters by sketching lines of action.</source>
        <translation>Posez des personnages en esquissant des lignes d’action.</translation>
    </message>
    <message>
        <source>A .linea project to open.</source>
        <translation>Un projet .linea à ouvrir.</translation>
    </message>
</context>
</TS>
