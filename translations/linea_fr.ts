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
</context>
<context>
    <name>ChangeCharacterCommand</name>
    <message>
        <source>Change Character</source>
        <translation>Changer de personnage</translation>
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
</context>
<context>
    <name>RemoveLastStrokeCommand</name>
    <message>
        <source>Remove Last Stroke</source>
        <translation>Retirer le dernier trait</translation>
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
        <source>The last stroke of this keyframe used this line</source>
        <translation>Le dernier trait de cette clé a utilisé cette ligne</translation>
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
    <message>
        <source>Frame %1 of %2</source>
        <translation>Image %1 sur %2</translation>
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
        <source>Click or drag in the ruler to scrub; drag keys to retime them. Segments: solid blue smooth, green linear, dashed orange step.</source>
        <translation>Cliquez ou glissez dans la règle pour parcourir ; glissez les clés pour les recaler. Segments : bleu plein lisse, vert linéaire, orange pointillé palier.</translation>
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
