"""The one catalogue of the core's messages: note codes → English and Macedonian templates.

The core emits :class:`robocalc.core.notes.Note` (a code and fields, angles in radians); this
module turns one into a line of text in the current language. No translation by pattern: each
code has a template per language, written with the book's terms.

Templates are ``str.format`` strings with three extra conversions of a field:

- ``{x:deg}``  radians shown in degrees, ``30°``, ``−45.5°`` (6 decimals at most, Unicode minus);
- ``{w:term}`` a term code (``"target"``) shown through the catalogue entry ``term.target``;
- a field that is itself a Note (or a list of notes) is rendered in the same language.

Any other format spec is Python's (``{r:.3g}``). Every code the core emits is in
:data:`CATALOGUE`, in this one file, so that a translator reads the whole core in one place.
"""

from __future__ import annotations

import math
import string
from typing import Any, Iterable

from robocalc.core.notes import Note
from robocalc.i18n import LANGUAGES

CATALOGUE: dict[str, dict[str, str]] = {
    # ---- terms used inside other messages ({what:term})
    "term.target": {"en": "target", "mk": "целта"},
    "term.wrist_centre": {"en": "the wrist centre", "mk": "центарот на дланката"},
    "term.wrist_point": {"en": "the wrist point", "mk": "точката на дланката"},

    # ---- inverse kinematics: branch labels (robocalc/core/ik)
    "ik.elbow.up": {"en": "elbow up", "mk": "лакт горе"},
    "ik.elbow.down": {"en": "elbow down", "mk": "лакт долу"},
    "ik.elbow.left": {"en": "elbow left", "mk": "лакт лево"},
    "ik.elbow.right": {"en": "elbow right", "mk": "лакт десно"},
    "ik.elbow.stretched": {"en": "elbow stretched", "mk": "лакт испружен"},
    "ik.elbow.folded": {"en": "elbow folded", "mk": "лакт свиткан"},
    "ik.elbow.either": {"en": "elbow up/down", "mk": "лакт горе/долу"},
    "ik.elbow.sign": {"en": "elbow {joint} {rel} 0", "mk": "лакт {joint} {rel} 0"},
    "ik.label.elbow_sign": {"en": "{elbow} ({joint} {rel} 0)", "mk": "{elbow} ({joint} {rel} 0)"},
    "ik.label.elbow_folded": {"en": "{elbow} ({joint} = 180°)", "mk": "{elbow} ({joint} = 180°)"},
    "ik.label.folded": {"en": "folded ({joint} = 180°)", "mk": "лакт свиткан ({joint} = 180°)"},
    "ik.label.heading": {"en": "heading φ", "mk": "насока φ"},
    "ik.label.numeric": {"en": "numeric {i}", "mk": "нумеричко {i}"},
    "ik.label.front": {"en": "front, {elbow}", "mk": "напред, {elbow}"},
    "ik.label.back": {"en": "back, {elbow}", "mk": "назад, {elbow}"},
    "ik.label.book": {"en": "{label} (the book's branch)", "mk": "{label} (решението во книгата)"},
    "ik.label.pair": {"en": "{a}, {b}", "mk": "{a}, {b}"},
    "ik.label.triple": {"en": "{a}, {b}, {c}", "mk": "{a}, {b}, {c}"},
    "ik.shoulder.right_root": {"en": "shoulder right (+√)", "mk": "рамо десно (+√)"},
    "ik.shoulder.left_root": {"en": "shoulder left (−√)", "mk": "рамо лево (−√)"},
    "ik.shoulder.front": {"en": "shoulder front", "mk": "рамо напред"},
    "ik.shoulder.back": {"en": "shoulder back", "mk": "рамо назад"},
    "ik.label.slide_reversed": {"en": "{shoulder}, slide reversed", "mk": "{shoulder}, обратно издолжување"},
    "ik.arm.right": {"en": "right arm", "mk": "десна рака"},
    "ik.arm.left": {"en": "left arm", "mk": "лева рака"},
    "ik.wrist.flipped": {"en": "{joint} < 0 (wrist flipped)", "mk": "{joint} < 0 (превртена дланка)"},
    "ik.wrist.singular": {"en": "wrist singular", "mk": "сингуларна дланка"},

    # ---- inverse kinematics: families (a joint left free)
    "ik.family.shoulder": {"en": "target at the shoulder: {joint} is arbitrary (shown with {joint} = 0)",
                           "mk": "целта е во рамото: {joint} е произволен (прикажано со {joint} = 0)"},
    "ik.family.shoulder_both": {"en": "target at the shoulder: {j1} and {j2} are arbitrary, {d} = 0",
                                "mk": "целта е во рамото: {j1} и {j2} се произволни, {d} = 0"},
    "ik.family.joint_axis": {"en": "target on the joint axis: {joint} is arbitrary (shown with {joint} = 0)",
                             "mk": "целта е на оската на зглобот: {joint} е произволен (прикажано со {joint} = 0)"},
    "ik.family.base_axis": {"en": "target on the base axis: {joint} is arbitrary (shown with {joint} = 0)",
                            "mk": "целта е на оската на основата: {joint} е произволен (прикажано со {joint} = 0)"},
    "ik.family.base_axis_at": {"en": "target on the base axis: {joint} is arbitrary (shown with {joint} = {value:deg})",
                               "mk": "целта е на оската на основата: {joint} е произволен "
                                     "(прикажано со {joint} = {value:deg})"},
    "ik.family.tool_axis": {"en": "{joint} turns the tool about its own axis: free for a point (shown as {value:deg})",
                            "mk": "{joint} ја врти алатката околу нејзината оска: слободен е за точка "
                                  "(прикажано како {value:deg})"},
    "ik.family.wc_base_axis": {"en": "the wrist centre is on the base axis: {joint} is arbitrary, the wrist makes up "
                                     "for it (shown with {joint} = 0)",
                               "mk": "центарот на дланката е на оската на основата: {joint} е произволен, дланката "
                                     "го надоместува (прикажано со {joint} = 0)"},
    "ik.family.wc_shoulder": {"en": "the wrist centre is at the shoulder ({d} = −{d4}): {joint} is arbitrary "
                                    "(shown with {joint} = 0)",
                              "mk": "центарот на дланката е во рамото ({d} = −{d4}): {joint} е произволен "
                                    "(прикажано со {joint} = 0)"},
    "ik.family.wc_shoulder_both": {"en": "the wrist centre is at the shoulder ({d} = −{d4}): {j1} and {j2} are "
                                         "arbitrary, the wrist makes up for them (shown with {j1} = {j2} = 0)",
                                   "mk": "центарот на дланката е во рамото ({d} = −{d4}): {j1} и {j2} се произволни, "
                                         "дланката ги надоместува (прикажано со {j1} = {j2} = 0)"},
    "ik.family.wrist_sum": {"en": "wrist singularity {j5} = 0°: only {j4} + {j6} = {value:deg} is determined "
                                  "(shown with {j4} = 0)",
                            "mk": "сингуларитет на дланката {j5} = 0°: определен е само збирот {j4} + {j6} = "
                                  "{value:deg} (прикажано со {j4} = 0)"},
    "ik.family.wrist_difference": {"en": "wrist singularity {j5} = 180°: only {j4} − {j6} = {value:deg} is "
                                         "determined (shown with {j4} = 0)",
                                   "mk": "сингуларитет на дланката {j5} = 180°: определена е само разликата "
                                         "{j4} − {j6} = {value:deg} (прикажано со {j4} = 0)"},
    "ik.family.p_base_axis": {"en": "p on the base axis: {joint} is not fixed by {equation} (shown with {joint} = "
                                    "0° and 180°)",
                              "mk": "p е на оската на основата: {joint} не е определен од {equation} (прикажано "
                                    "со {joint} = 0° и 180°)"},
    "ik.family.theta234_free": {"en": "θ5 = 0° or 180°: θ234 = θ2 + θ3 + θ4 is free and only θ234 ± θ6 is "
                                      "determined (shown with the last link along the reach)",
                                "mk": "θ5 = 0° или 180°: θ234 = θ2 + θ3 + θ4 е слободен и определено е само "
                                      "θ234 ± θ6 (прикажано со последниот крак во правецот на дофатот)"},
    "ik.family.axis_through_point_1": {"en": "{joints} turns about an axis through the target point: arbitrary "
                                             "(shown with {joints} = 0)",
                                       "mk": "{joints} ротира околу оска низ целната точка: произволна вредност "
                                             "(прикажано со {joints} = 0)"},
    "ik.family.axis_through_point": {"en": "{joints} turn about an axis through the target point: arbitrary "
                                           "(shown with {joints} = 0)",
                                     "mk": "{joints} ротираат околу оска низ целната точка: произволни вредности "
                                           "(прикажано со {joints} = 0)"},

    # ---- inverse kinematics: notes on a result
    "ik.note.limits_left_out": {"en": "{n} branch(es) outside the joint limits left out",
                                "mk": "{n} гранки надвор од границите на зглобовите се изоставени"},
    "ik.note.more_orientation": {"en": "{n} more branch(es) reach the position with another orientation (give only "
                                       "the point, e.g. --xyz, to see them)",
                                 "mk": "уште {n} гранки ја достигнуваат позицијата со друга ориентација (дадете "
                                       "само точка, на пр. --xyz, за да ги видите)"},
    "ik.note.more_heading": {"en": "{n} more branch(es) reach the point with another heading (leave out --phi to "
                                   "see them)",
                             "mk": "уште {n} гранки ја достигнуваат точката со друга насока (изоставете --phi за "
                                   "да ги видите)"},
    "ik.note.failed_fk": {"en": "{n} candidate(s) failed the FK check (residual > {tol:g}) and were left out",
                          "mk": "{n} кандидати не ја поминаа FK проверката (грешка > {tol:g}) и се изоставени"},
    "ik.note.rounded_rotation": {"en": "the target's rotation has rounded entries (‖RᵀR−I‖ = {err:.2g}): solved for "
                                       "the nearest rotation",
                                 "mk": "ротацијата на целта има заокружени елементи (‖RᵀR−I‖ = {err:.2g}): решено "
                                       "е за најблиската ротација"},
    "ik.note.rounded_fit": {"en": "the target's entries are rounded and this arm cannot reproduce them exactly: each "
                                  "branch is the closest fit (FK residual up to {r:.1g})",
                            "mk": "елементите на целта се заокружени и оваа рака не може точно да ги постигне: "
                                  "секоја гранка е најблиското приближување (FK грешка до {r:.1g})"},
    "ik.note.heading_fit": {"en": "{n} joints cannot fit a point and a heading φ exactly unless they agree: each "
                                  "branch is the closest fit (FK residual up to {r:.1g}, position and φ in radians)",
                            "mk": "{n} зглоба не можат точно да постигнат точка и насока φ освен ако тие се "
                                  "усогласени: секоја гранка е најблиското приближување (FK грешка до {r:.1g}, "
                                  "позиција и φ во радијани)"},
    "ik.note.unknown_solver": {"en": "the robot names the IK solver {solver!r}, which does not exist (solvers: "
                                     "{solvers}); solved numerically",
                               "mk": "роботот го наведува решавачот {solver!r}, кој не постои (решавачи: "
                                     "{solvers}); решено е нумерички"},
    "ik.note.closed_form_na": {"en": "closed form not applicable ({reason}); solved numerically",
                               "mk": "аналитичкото решение не е применливо ({reason}); решено е нумерички"},
    "ik.note.closed_form_rounded": {"en": "the closed form finds no exact solution for the rounded target "
                                          "({reason}); the closest fit was found numerically",
                                    "mk": "аналитичкото решение нема точно решение за заокружената цел ({reason}); "
                                          "најблиското приближување е најдено нумерички"},
    "ik.note.redundant": {"en": "the arm is redundant for this target: the solutions form a continuum; {shown} of "
                                "the points the {seeds} seeded starts converged to are shown",
                          "mk": "раката е редундантна за оваа цел: решенијата образуваат континуум; прикажани се "
                                "{shown} од точките кон кои конвергираа {seeds} почетни конфигурации"},
    "ik.note.singular_continuum": {"en": "near a singular configuration the closest fits of the rounded target form "
                                         "a continuum; {shown} of the {total} the starts converged to are shown",
                                   "mk": "близу до сингуларна конфигурација најблиските приближувања на "
                                         "заокружената цел образуваат континуум; прикажани се {shown} од {total} "
                                         "до кои конвергираа почетните конфигурации"},
    "ik.note.numeric": {"en": "numeric: {n} distinct solution(s) from {seeds} seeded starts; other branches may exist",
                        "mk": "нумерички: {n} различни решенија од {seeds} почетни конфигурации; може да постојат "
                              "и други гранки"},

    # ---- inverse kinematics: no solution (errors.NoSolutionError)
    "ik.reach_beyond": {"en": "{what:term} is out of reach: it is {dist:.6g} from the shoulder, {excess:.6g} beyond "
                              "the reach {reach:.6g}",
                        "mk": "{what:term} е надвор од дофатот: оддалеченоста од рамото е {dist:.6g}, за "
                              "{excess:.6g} поголема од дофатот {reach:.6g}"},
    "ik.reach_inside": {"en": "{what:term} is out of reach: it is {dist:.6g} from the shoulder, inside the inner "
                              "limit {inner:.6g}",
                        "mk": "{what:term} е надвор од дофатот: оддалеченоста од рамото е {dist:.6g}, помала од "
                              "внатрешната граница {inner:.6g}"},
    "ik.reach_slide": {"en": "target is out of reach: no slide extension puts the tip at distance {dist:.6g} from "
                             "the axis",
                       "mk": "целта е надвор од дофатот: ниедно издолжување на лизгачот не го доведува врвот на "
                             "оддалеченост {dist:.6g} од оската"},
    "ik.reach_radial": {"en": "target is out of reach of the radial slide",
                        "mk": "целта е надвор од дофатот на радијалниот лизгач"},
    "ik.reach_offset_d2": {"en": "target is out of reach: r = √(p_x² + p_y²) = {r:.6g} is less than the shoulder "
                                 "offset d2 = {d2:.6g} (2.215)",
                           "mk": "целта е надвор од дофатот: r = √(p_x² + p_y²) = {r:.6g} е помало од "
                                 "поместувањето на рамото d2 = {d2:.6g} (2.215)"},
    "ik.reach_c3": {"en": "target is out of reach: |C3| > 1 in (2.228) for every θ1 and θ234 (reach a2 + a3 + a4 = "
                          "{reach:.6g})",
                    "mk": "целта е надвор од дофатот: |C3| > 1 во (2.228) за секои θ1 и θ234 (дофат a2 + a3 + a4 = "
                          "{reach:.6g})"},
    "ik.reach_offset_wc": {"en": "target is out of reach: the wrist centre is {dist:.6g} from the base axis, less "
                                 "than the shoulder offset {offset:.6g}",
                           "mk": "целта е надвор од дофатот: центарот на дланката е на {dist:.6g} од оската на "
                                 "основата, помалку од поместувањето на рамото {offset:.6g}"},
    "ik.no_candidates": {"en": "no inverse-kinematics solution", "mk": "нема решение на инверзната кинематика"},
    "ik.all_outside_limits": {"en": "all {n} branch(es) reaching the target lie outside the joint limits",
                              "mk": "сите {n} гранки што ја достигнуваат целта се надвор од границите на зглобовите"},
    "ik.wrong_orientation": {"en": "no branch reproduces the target pose: the position is reachable, but not with "
                                   "this orientation",
                             "mk": "ниедна гранка не ја постигнува целната положба: позицијата е достижна, но не "
                                   "со оваа ориентација"},
    "ik.wrong_heading": {"en": "no branch reaches the point with this heading φ: the point is reachable, but not "
                               "with this φ (leave out --phi to see its branches)",
                         "mk": "ниедна гранка не ја достигнува точката со оваа насока φ: точката е достижна, но не "
                               "со оваа φ (изоставете --phi за да ги видите нејзините гранки)"},
    "ik.wrong_orientation_best": {"en": "no branch reproduces the target pose: the position may be reachable, but "
                                        "not with this orientation (best FK residual {r:.6g})",
                                  "mk": "ниедна гранка не ја постигнува целната положба: позицијата можеби е "
                                        "достижна, но не со оваа ориентација (најмала FK грешка {r:.6g})"},
    "ik.no_branch_best": {"en": "no branch reaches the target (best FK residual {r:.6g})",
                          "mk": "ниедна гранка не ја достигнува целта (најмала FK грешка {r:.6g})"},
    "ik.numeric_failed": {"en": "no inverse-kinematics solution found from {starts} starts (best residual: "
                                "position {p:.3g}, orientation {o:.3g} rad); the target is probably out of reach",
                          "mk": "не е најдено решение на инверзната кинематика од {starts} почетни конфигурации "
                                "(најмала грешка: позиција {p:.3g}, ориентација {o:.3g} rad); целта веројатно е "
                                "надвор од дофатот"},

    # ---- inverse kinematics: a target or a solver that does not fit (errors.InputError)
    "ik.needs_standard": {"en": "the analytic solver {solver} needs standard D-H; use --method numeric",
                          "mk": "аналитичкиот решавач {solver} бара стандардна D-H конвенција; користете "
                                "--method numeric"},
    "ik.needs_joints": {"en": "the analytic solver {solver} needs joints {types}, {robot} has {has}; use --method "
                              "numeric",
                        "mk": "аналитичкиот решавач {solver} бара зглобови {types}, а {robot} има {has}; "
                              "користете --method numeric"},
    "ik.needs_alpha": {"en": "the analytic solver {solver} needs α{i} = {alpha_deg:g}°; use --method numeric",
                       "mk": "аналитичкиот решавач {solver} бара α{i} = {alpha_deg:g}°; користете --method numeric"},
    "ik.needs_alpha_90": {"en": "the analytic solver {solver} needs α{i} = ±90°; use --method numeric",
                          "mk": "аналитичкиот решавач {solver} бара α{i} = ±90°; користете --method numeric"},
    "ik.needs_zero": {"en": "the analytic solver {solver} needs {what}{i} = 0; use --method numeric",
                      "mk": "аналитичкиот решавач {solver} бара {what}{i} = 0; користете --method numeric"},
    "ik.needs_spherical_wrist": {"en": "the analytic solver {solver} needs a spherical wrist (a4 = a5 = d5 = 0, "
                                       "α4 = −α5 = ±90°); use --method numeric",
                                 "mk": "аналитичкиот решавач {solver} бара сферична дланка (a4 = a5 = d5 = 0, "
                                       "α4 = −α5 = ±90°); користете --method numeric"},
    "ik.needs_slides": {"en": "the analytic solver {solver} needs a vertical then a horizontal slide; use --method "
                              "numeric",
                        "mk": "аналитичкиот решавач {solver} бара вертикален, па хоризонтален лизгач; користете "
                              "--method numeric"},
    "ik.planar3r_point": {"en": "a planar 3R arm is redundant for a point: give the orientation (--phi) or use "
                                "--method numeric",
                          "mk": "планарната 3R рака е редундантна за точка: дадете ја ориентацијата (--phi) или "
                                "користете --method numeric"},
    "ik.scara_height": {"en": "a SCARA target needs a height: give a 4x4 pose or --xyz",
                        "mk": "на целта на SCARA ѝ треба висина: дадете 4x4 положба или --xyz"},
    "ik.cylindrical_height": {"en": "a cylindrical-arm target needs a height: give a 4x4 pose or --xyz",
                              "mk": "на целта на цилиндричната рака ѝ треба висина: дадете 4x4 положба или --xyz"},
    "ik.target_not_finite": {"en": "the target has non-finite entries", "mk": "целта има елементи што не се конечни"},
    "ik.phi_with_pose": {"en": "--phi goes with a point target (--xy), not with a 4x4 pose",
                         "mk": "--phi оди со точка како цел (--xy), не со 4x4 положба"},
    "ik.phi_with_planar": {"en": "--phi goes with a planar point (x, y)", "mk": "--phi оди со точка во рамнина (x, y)"},
    "ik.target_shape": {"en": "an IK target is a 4x4 transform or a point (x, y[, z]), got shape {shape}",
                        "mk": "целта на инверзната кинематика е трансформација 4x4 или точка (x, y[, z]), а е "
                              "дадена форма {shape}"},
    "ik.point_with_tool": {"en": "a point target with a tool offset needs --method numeric",
                           "mk": "точка како цел со поместување на алатот бара --method numeric"},
    "ik.unknown_method": {"en": "unknown IK method {method!r}: choose {choices}",
                          "mk": "непознат метод за инверзна кинематика {method!r}: изберете {choices}"},
    "ik.pose_needed": {"en": "{robot} has {n} joints: give a 4x4 pose, not a point",
                       "mk": "{robot} има {n} зглобови: дадете 4x4 положба, не точка"},
    "ik.no_analytic": {"en": "{robot} has no analytic IK solver; use --method numeric (solvers exist for: {solvers})",
                       "mk": "{robot} нема аналитички решавач; користете --method numeric (решавачи постојат за: "
                             "{solvers})"},
    "ik.no_batch": {"en": "vectorised IK exists for {solvers}, not {robot}",
                    "mk": "векторизирана инверзна кинематика постои за {solvers}, не за {robot}"},

    # ---- robots and D-H tables (robocalc/core/robot.py, core/dh.py, robocalc/robots.py)
    "term.base": {"en": "base", "mk": "основата"},
    "term.tool": {"en": "tool", "mk": "алатот"},
    "robot.joint_type": {"en": "joint type must be R or P, not {type!r}",
                         "mk": "типот на зглобот мора да биде R или P, а не {type!r}"},
    "robot.revolute_constant": {"en": "θ is the variable of a revolute joint; put a constant part in offset",
                                "mk": "θ е променливата на ротационен зглоб; константниот дел ставете го во offset"},
    "robot.prismatic_constant": {"en": "d is the variable of a prismatic joint; put a constant part in offset",
                                 "mk": "d е променливата на транслаторен зглоб; константниот дел ставете го во "
                                       "offset"},
    "robot.no_joints": {"en": "a robot needs at least one joint", "mk": "на роботот му треба барем еден зглоб"},
    "robot.max_joints": {"en": "at most {n} joints", "mk": "најмногу {n} зглобови"},
    "robot.names_differ": {"en": "joint names must differ: {names}", "mk": "имињата на зглобовите мора да се "
                                                                             "различни: {names}"},
    "robot.length_is_joint": {"en": "{name} is both a length of the table and a joint variable; rename the length",
                              "mk": "{name} е и должина во табелата и променлива на зглоб; преименувајте ја "
                                    "должината"},
    "robot.no_length": {"en": "{robot} has no length named {names} (its symbols: {known})",
                        "mk": "{robot} нема должина со име {names} (неговите симболи: {known})"},
    "robot.no_length_no_symbols": {"en": "{robot} has no length named {names} (its symbols: none)",
                                   "mk": "{robot} нема должина со име {names} (нема симболи)"},
    "robot.entry": {"en": "joint {i} {entry}", "mk": "зглоб {i} {entry}"},
    "robot.not_number_or_length": {"en": "{what}: {value!r} is not a number or a length name",
                                   "mk": "{what}: {value!r} не е број ниту име на должина"},
    "robot.no_value": {"en": "{robot}: {name} has no value; give it with --param {name}=...",
                       "mk": "{robot}: {name} нема вредност; дадете ја со --param {name}=..."},
    "robot.n_values": {"en": "{robot} has {n} joints ({names}); got {got} value(s)",
                       "mk": "{robot} има {n} зглобови ({names}); дадени се {got} вредности"},
    "robot.not_transform": {"en": "{what:term} must be a 4x4 transform",
                            "mk": "{what:term} мора да биде трансформација 4x4"},
    "dh.convention": {"en": "unknown D-H convention {convention!r}: choose standard or modified",
                      "mk": "непозната D-H конвенција {convention!r}: изберете standard или modified"},
    "dh.table_rows": {"en": "a D-H table needs rows of four values θ, d, a, α",
                      "mk": "на D-H табелата ѝ требаат редови од четири вредности θ, d, a, α"},
    "dh.n_values": {"en": "{n} joint values needed, got {got}",
                    "mk": "потребни се {n} вредности на зглобовите, а се дадени {got}"},
    "robots.motion_form": {"en": '{what}: each motion is a list like ["rotz", 90] or ["trans", 0, 0, 1]',
                           "mk": '{what}: секое движење е листа како ["rotz", 90] или ["trans", 0, 0, 1]'},
    "robots.unknown_motion": {"en": "{what}: unknown motion {op!r}", "mk": "{what}: непознато движење {op!r}"},
    "robots.not_a_number": {"en": "{what}: expected a number, got {value!r}",
                            "mk": "{what}: се очекува број, а е дадено {value!r}"},
    "robots.not_a_number_type": {"en": "{what}: expected a number, got {type}",
                                 "mk": "{what}: се очекува број, а е дадено {type}"},
    "robots.not_finite": {"en": "{what}: not a finite number", "mk": "{what}: не е конечен број"},
    "robots.not_table": {"en": "a robot file is a TOML table", "mk": "датотеката на роботот е TOML-табела"},
    "robots.joints_list": {"en": "{source}: 'joints' must be a non-empty list of D-H rows",
                           "mk": "{source}: 'joints' мора да биде непразна листа од D-H редови"},
    "robots.joints_list_robot": {"en": "robot: 'joints' must be a non-empty list of D-H rows",
                                 "mk": "робот: 'joints' мора да биде непразна листа од D-H редови"},
    "robots.joint_form": {"en": 'joint {i}: expected a table like {{type = "R", d = 0, a = 0, alpha = 90}}',
                          "mk": 'зглоб {i}: се очекува табела како {{type = "R", d = 0, a = 0, alpha = 90}}'},
    "robots.unknown_keys": {"en": "joint {i}: unknown key(s) {keys}", "mk": "зглоб {i}: непознати клучеви {keys}"},
    "robots.joint_type": {"en": "joint {i}: type must be R or P", "mk": "зглоб {i}: типот мора да биде R или P"},
    "robots.limits_form": {"en": "joint {i}: limits = [low, high]", "mk": "зглоб {i}: limits = [долна, горна]"},
    "robots.limits_order": {"en": "joint {i}: lower limit above upper limit",
                            "mk": "зглоб {i}: долната граница е над горната"},
    "robots.revolute_theta": {"en": "joint {i}: θ is the variable of a revolute joint; use offset for a constant "
                                    "part",
                              "mk": "зглоб {i}: θ е променливата на ротационен зглоб; за константен дел користете "
                                    "offset"},
    "robots.prismatic_d": {"en": "joint {i}: d is the variable of a prismatic joint; use offset for a constant part",
                           "mk": "зглоб {i}: d е променливата на транслаторен зглоб; за константен дел користете "
                                 "offset"},
    "robots.params_table": {"en": "params must be a table of name = value",
                            "mk": "params мора да биде табела од име = вредност"},
    "robots.param_name": {"en": "params: {name!r} is not a valid length name",
                          "mk": "params: {name!r} не е важечко име на должина"},
    "robots.frame_form": {"en": "{key}: a 4x4 list of rows or a list of motions",
                          "mk": "{key}: листа од редови 4x4 или листа од движења"},
    "robots.cannot_read": {"en": "cannot read robot file {path}: {reason}",
                           "mk": "не може да се прочита датотеката на роботот {path}: {reason}"},
    "robots.too_large": {"en": "robot file {path} is larger than {n} bytes",
                         "mk": "датотеката на роботот {path} е поголема од {n} бајти"},
    "robots.not_toml": {"en": "{path}: not valid TOML: {reason}", "mk": "{path}: не е важечки TOML: {reason}"},
    "robots.none_given": {"en": "no robot given", "mk": "не е даден робот"},
    "robots.unknown": {"en": "unknown robot {name!r}: choose one of {names} or give a .toml file",
                       "mk": "непознат робот {name!r}: изберете еден од {names} или дадете .toml датотека"},
    "robots.dh_too_long": {"en": "D-H table too long", "mk": "D-H табелата е предолга"},
    "robots.dh_empty": {"en": "empty D-H table: give rows 'θ d a α' separated by ';'",
                        "mk": "празна D-H табела: дадете редови 'θ d a α' одделени со ';'"},
    "robots.dh_row_entries": {"en": "D-H row {i} ({row!r}): need 4 entries θ d a α, got {got}",
                              "mk": "D-H редот {i} ({row!r}): потребни се 4 елементи θ d a α, а се дадени {got}"},
    "robots.dh_row_variable": {"en": "D-H row {i} ({row!r}): mark exactly one joint variable, q in the θ column "
                                     "(revolute) or in the d column (prismatic)",
                               "mk": "D-H редот {i} ({row!r}): означете точно една променлива на зглоб, q во "
                                     "колоната θ (ротационен) или во колоната d (транслаторен)"},
    "robots.dh_prismatic_theta": {"en": "D-H row {i}: a prismatic joint's θ must be a number",
                                  "mk": "D-H редот {i}: θ на транслаторен зглоб мора да биде број"},

    # ---- inverse kinematics: --steps titles and labels (robocalc/core/ik, trace entries)
    "ik.step.wc_p": {"en": "p_x, p_y, p_z (wrist centre, (2.213))",
                     "mk": "p_x, p_y, p_z (центарот на дланката, (2.213))"},
    "ik.step.wc_formula": {"en": "wrist centre p_c = p − d6·a (2.213)",
                           "mk": "центарот на дланката p_c = p − d6·a (2.213)"},
    "ik.step.r03": {"en": "0R3 ({branch})", "mk": "0R3 ({branch})"},
    "ik.step.r36": {"en": "3R6 = (0R3)⁻¹·0R6 (2.219), {branch}", "mk": "3R6 = (0R3)⁻¹·0R6 (2.219), {branch}"},
    "ik.step.shoulder_right": {"en": "shoulder right", "mk": "рамо десно"},
    "ik.step.theta1_pair": {"en": "θ1 = atan2(p_y, p_x), θ1 + 180° (from p_x·S1 − p_y·C1 = 0)",
                            "mk": "θ1 = atan2(p_y, p_x), θ1 + 180° (од p_x·S1 − p_y·C1 = 0)"},
    "ik.step.theta234": {"en": "θ234 = atan2(a_z, C1·a_x + S1·a_y), + 180° (2.230) for each θ1",
                         "mk": "θ234 = atan2(a_z, C1·a_x + S1·a_y), + 180° (2.230) за секој θ1"},
    "ik.step.c3": {"en": "C3 (2.228) for each (θ1, θ234); |C3| > 1 is unreachable",
                   "mk": "C3 (2.228) за секој пар (θ1, θ234); |C3| > 1 е надвор од дофатот"},
    "ik.step.front": {"en": "front", "mk": "напред"},
    "ik.step.back": {"en": "back", "mk": "назад"},
    "ik.step.plus_180": {"en": "{side} + 180°", "mk": "{side} + 180°"},
    "ik.step.arms": {"en": "{joint} (right, left arm)", "mk": "{joint} (десна, лева рака)"},
    "ik.step.arm_right": {"en": "right", "mk": "десна"},
    "ik.step.arm_left": {"en": "left", "mk": "лева"},
    "ik.step.right_arm_elbows": {"en": "{joint} (right arm: two elbows)", "mk": "{joint} (десна рака: два лакта)"},
    "ik.step.wrist_point": {"en": "wrist point (x − l3·Cφ, y − l3·Sφ)",
                            "mk": "точката на дланката (x − l3·Cφ, y − l3·Sφ)"},
    "ik.step.height": {"en": "d2 (height) from z", "mk": "d2 (висина) од z"},

    # ---- command line: inverse kinematics (robocalc/cli/ik.py)
    "ik.cli.target_shape": {"en": "an IK target is a 4x4 transform, got {rows}x{cols}",
                            "mk": "целта на инверзната кинематика е трансформација 4x4, а е дадена {rows}x{cols}"},
    "ik.cli.dh_target_only": {"en": "with --dh give only the target", "mk": "со --dh дајте ја само целта"},
    "ik.cli.batch_no_target": {"en": "with --batch the poses come from the file: give no target on the line",
                               "mk": "со --batch положбите се читаат од датотеката: не давајте цел во командата"},
    "ik.cli.batch_no_poses": {"en": "batch input has no poses", "mk": "внесот за --batch нема положби"},
    "ik.cli.batch_max": {"en": "at most {n} poses in one batch", "mk": "најмногу {n} положби во еден --batch"},
    "ik.cli.batch_pose_numbers": {"en": 'batch pose {k}: a 4x4 list of numbers, or {{"T": 4x4}}',
                                  "mk": 'положба {k} од --batch: листа 4x4 од броеви или {{"T": 4x4}}'},
    "ik.cli.batch_pose_shape": {"en": "batch pose {k}: a 4x4 transform, got shape {shape}",
                                "mk": "положба {k} од --batch: трансформација 4x4, а е дадена форма {shape}"},
    "ik.cli.batch_csv_header": {"en": "CSV batch: a header with the columns nx, ny, nz, ox, …, pz (as fk --batch "
                                      "writes)",
                                "mk": "CSV за --batch: заглавие со колоните nx, ny, nz, ox, …, pz (како што ги "
                                      "запишува fk --batch)"},
    "ik.cli.batch_csv_line": {"en": "CSV batch line {k}: 12 numbers nx … pz expected",
                              "mk": "ред {k} од CSV за --batch: се очекуваат 12 броеви nx … pz"},
    "ik.cli.batch_failed": {"en": "{failed} of {n} poses have no solution or are invalid",
                            "mk": "{failed} од {n} положби немаат решение или се невалидни"},

    # ---- command line: robots, fk and dh (robocalc/cli/robot.py)
    "fk.n_values": {"en": "{robot} has {n} joints ({names}); got {got} values",
                    "mk": "{robot} има {n} зглобови ({names}); дадени се {got} вредности"},
    "fk.n_values_1": {"en": "{robot} has {n} joints ({names}); got {got} value",
                      "mk": "{robot} има {n} зглобови ({names}); дадена е {got} вредност"},
    "fk.no_value": {"en": "{robot}: no value for {names}; give --param {first}=...",
                    "mk": "{robot}: нема вредност за {names}; дадете --param {first}=..."},
    "fk.give_values": {"en": "give the joint values of {robot}: {names} (or --symbolic for 0T{n} in symbols)",
                       "mk": "дајте ги вредностите на зглобовите на {robot}: {names} (или --symbolic за 0T{n} во "
                             "симболи)"},
    "fk.dh_values_only": {"en": "with --dh give only the joint values",
                          "mk": "со --dh дајте ги само вредностите на зглобовите"},
    "fk.symbolic_no_values": {"en": "--symbolic shows 0T_n in symbols: give no joint values",
                              "mk": "--symbolic ја прикажува 0T_n во симболи: не давајте вредности на зглобовите"},
    "fk.batch_no_values": {"en": "with --batch the joint values come from the file: give none on the line",
                           "mk": "со --batch вредностите на зглобовите се читаат од датотеката: не давајте ги "
                                 "во командата"},
    "batch.empty": {"en": "batch input is empty", "mk": "внесот за --batch е празен"},
    "fk.batch_no_rows": {"en": "batch input has no configurations", "mk": "внесот за --batch нема конфигурации"},
    "fk.batch_max": {"en": "at most {n} configurations in one batch",
                     "mk": "најмногу {n} конфигурации во еден --batch"},
    "batch.json_line": {"en": "batch line {k}: not JSON ({reason})",
                        "mk": "ред {k} од --batch: не е JSON ({reason})"},
    "fk.batch_json_form": {"en": 'JSON batch: a list of joint-value lists, or lines like {{"q": [...]}}',
                           "mk": 'JSON за --batch: листа од листи со вредности на зглобовите или редови како '
                                 '{{"q": [...]}}'},
    "fk.batch_row_size": {"en": "batch row {k}: {robot} needs {n} values, got {got}",
                          "mk": "ред {k} од --batch: за {robot} се потребни {n} вредности, а се дадени {got}"},
    "fk.batch_where": {"en": "batch row {k}, value {i}", "mk": "ред {k} од --batch, вредност {i}"},
    "fk.batch_entry": {"en": "{where}: {error}", "mk": "{where}: {error}"},
    "fk.batch_not_number": {"en": "{where}: expected a number, got {value!r}",
                            "mk": "{where}: се очекува број, а е дадено {value!r}"},
    "fk.batch_not_finite": {"en": "{where}: not a finite number", "mk": "{where}: не е конечен број"},
    "fk.format": {"en": "--format must be csv or jsonl, not {format!r}",
                  "mk": "--format мора да биде csv или jsonl, а не {format!r}"},

    # ---- calculator hints (issue 8)
    "calc.reflection": {
        "en": "a reflection, not a rotation: the columns are orthonormal (‖RᵀR−I‖ = {err:.3g}) but det = {det:.6g}, "
              "a left-handed frame (is one axis reversed?); --force cannot repair it",
        "mk": "рефлексија, а не ротација: колоните се ортонормирани (‖RᵀR−I‖ = {err:.3g}), но det = {det:.6g}, "
              "лев координатен систем (дали е свртена една оска?); --force не може да ја поправи"},

    "calc.misprint": {"en": "{entry} = {given:.6g} — a rotation needs {value:.4g} there; a misprint?",
                      "mk": "{entry} = {given:.6g} — за ротација таму треба {value:.4g}; печатна грешка?"},
    "calc.forced_distance": {
        "en": "the rotation used differs from the matrix given by up to {d:.3g} in an entry "
              "({entry}: {given:.6g} → {used:.4g})",
        "mk": "употребената ротација се разликува од дадената матрица до {d:.3g} во еден елемент "
              "({entry}: {given:.6g} → {used:.4g})"},

    "calc.chain_mixed": {
        "en": "{steps} has no prefix and is read in the reference frame (pre-multiplied), among moving-frame "
              "steps {moving}: if it is along n, o, a write moving:{steps} or --frame moving",
        "mk": "{steps} нема префикс и се чита во референтниот систем (множи одлево), меѓу чекорите во "
              "подвижниот систем {moving}: ако е по n, o, a, напишете moving:{steps} или --frame moving"},
    "calc.frame_option": {"en": "--frame is moving or fixed, not {frame!r}",
                          "mk": "--frame е moving (подвижен) или fixed (референтен), а не {frame!r}"},

    "calc.unknown_unit": {"en": "unknown unit '{unit}' after {number}: the units are {units} (degrees without one)",
                          "mk": "непозната единица '{unit}' по {number}: единиците се {units} (без единица: степени)"},
    "calc.length_unit": {"en": "lengths take no unit: write {number} (in the unit of the exercise), not {number} {unit}",
                         "mk": "должините немаат единица: напишете {number} (во единицата на задачата), а не "
                               "{number} {unit}"},
    "calc.unit_vector": {"en": "'{name}' is not a name here: write a vector by its components, e.g. {vector} "
                               "for {number}{name}",
                         "mk": "'{name}' не е име овде: векторот напишете го со компонентите, на пр. {vector} "
                               "за {number}{name}"},

    "calc.check_dir": {"en": "{path} is a folder: 'check' reads one answer file; grade a folder with "
                             "'robocalc grade {path}'",
                       "mk": "{path} е папка: 'check' чита една датотека со одговори; папка се оценува со "
                             "'robocalc grade {path}'"},

    "calc.axis_hint": {"en": "an axis is x, y, z, n, o, a or a vector such as [1,1,0]",
                       "mk": "оската е x, y, z, n, o, a или вектор, на пр. [1,1,0]"},

    # ---- parser: positions and hints (robocalc/parsing, errors.ParseError)
    "parse.at_column": {"en": "{what} at column {col}", "mk": "{what} во колона {col}"},
    "parse.at_line_column": {"en": "{what} at line {line}, column {col}",
                             "mk": "{what} во ред {line}, колона {col}"},
    "parse.hinted": {"en": "{what} ({hint})", "mk": "{what} ({hint})"},
    "parse.did_you_mean": {"en": "did you mean '{word}'?", "mk": "дали мислевте на '{word}'?"},
    "parse.hint_cyrillic": {"en": "a Cyrillic letter: type names in Latin letters",
                            "mk": "кирилска буква: имињата пишувајте ги со латиница"},
    "parse.hint_decimal_point": {"en": "use a decimal point: {whole}.{fraction}",
                                 "mk": "користете децимална точка: {whole}.{fraction}"},
    "parse.either": {"en": "{a} or {b}", "mk": "{a} или {b}"},

    # ---- parser: syntax
    "parse.end": {"en": "unexpected end of input", "mk": "неочекуван крај на внесот"},
    "parse.character": {"en": "unexpected character {char!r}", "mk": "неочекуван знак {char!r}"},
    "parse.unexpected": {"en": "unexpected '{token}'", "mk": "неочекувано '{token}'"},
    "parse.list_not_allowed": {"en": "unexpected '[' (a list is not allowed here)",
                               "mk": "неочекувано '[' (листа не е дозволена овде)"},
    "parse.unclosed": {"en": "unclosed '{bracket}'", "mk": "незатворена заграда '{bracket}'"},
    "parse.empty": {"en": "empty input", "mk": "празен внес"},
    "parse.empty_list": {"en": "empty list", "mk": "празна листа"},
    "parse.unknown_name": {"en": "unknown name '{name}'", "mk": "непознато име '{name}'"},
    "parse.unknown_function": {"en": "unknown function '{name}'", "mk": "непозната функција '{name}'"},
    "parse.implicit_product": {"en": "implicit multiplication: write {left}*{right}",
                               "mk": "имплицитно множење: напишете {left}*{right}"},
    "parse.attribute": {"en": "attribute access is not allowed", "mk": "пристап до атрибути не е дозволен"},
    "parse.not_a_variable": {"en": "'{name}' is not a variable of this exercise",
                             "mk": "'{name}' не е променлива во оваа задача"},
    "parse.uses_not_a_variable": {"en": "'{name}' uses {symbol}, which is not a variable of this exercise",
                                  "mk": "'{name}' користи {symbol}, што не е променлива во оваа задача"},
    "parse.function_without_call": {"en": "'{name}' is a function: write {name}(...)",
                                    "mk": "'{name}' е функција: напишете {name}(...)"},
    "parse.unit_without_number": {"en": "unit '{unit}' without a number", "mk": "единица '{unit}' без број"},
    "parse.arguments_1": {"en": "{name} takes 1 argument, got {got}",
                          "mk": "{name} прима 1 аргумент, а се дадени {got}"},
    "parse.arguments": {"en": "{name} takes {n} arguments, got {got}",
                        "mk": "{name} прима {n} аргументи, а се дадени {got}"},
    "parse.malformed_number": {"en": "malformed number '{text}.'", "mk": "неправилно напишан број '{text}.'"},
    "parse.nested_list_row": {"en": "a nested list must be one row", "mk": "вгнездена листа мора да биде еден ред"},
    "parse.lists_too_deep": {"en": "lists nested too deeply", "mk": "премногу длабоко вгнездување"},
    "parse.mixed_list": {"en": "cannot mix numbers and lists", "mk": "не може да се мешаат броеви и листи"},
    "eval.no_value": {"en": "no value for '{name}'", "mk": "нема вредност за '{name}'"},

    # ---- parser: values out of a function's domain (parsing.DomainError)
    "domain.division_by_zero": {"en": "division by zero", "mk": "делење со нула"},
    "domain.zero_negative_power": {"en": "division by zero (0 to a negative power)",
                                   "mk": "делење со нула (0 на негативен степен)"},
    "domain.math": {"en": "math domain error: {what}", "mk": "математичка грешка (надвор од доменот): {what}"},
    "domain.sqrt": {"en": "sqrt of a negative number", "mk": "sqrt од негативен број"},
    "domain.log": {"en": "log of a number ≤ 0", "mk": "log од број ≤ 0"},
    "domain.asin": {"en": "asin of a number outside [-1, 1]", "mk": "asin од број надвор од [-1, 1]"},
    "domain.acos": {"en": "acos of a number outside [-1, 1]", "mk": "acos од број надвор од [-1, 1]"},
    "domain.undefined": {"en": "{name} is undefined here", "mk": "{name} не е дефинирана овде"},
    "domain.fractional_power": {"en": "negative number to a fractional power",
                                "mk": "негативен број на нецел степен"},
    "domain.not_finite_real": {"en": "the exact value is not a finite real number",
                               "mk": "точната вредност не е конечен реален број"},

    # ---- parser: safety bounds (errors.LimitError, parsing.LIMITS)
    "limit.too_large": {"en": "number too large", "mk": "премногу голем број"},
    "limit.number_length": {"en": "number literal longer than {n} characters", "mk": "број подолг од {n} знаци"},
    "limit.exponent": {"en": "exponent too large (limit {n})", "mk": "премногу голем степенов показател (граница {n})"},
    "limit.depth": {"en": "nesting deeper than {n} levels", "mk": "вгнездување подлабоко од {n} нивоа"},
    "limit.expression_depth": {"en": "expression nested too deeply", "mk": "премногу длабоко вгнездување"},
    "limit.nesting": {"en": "nesting too deep", "mk": "премногу длабоко вгнездување"},
    "limit.json_depth": {"en": "JSON nested too deeply", "mk": "премногу длабоко вгнездување"},
    "limit.input_depth": {"en": "input nested too deeply", "mk": "влезот е премногу вгнезден"},
    "limit.entries": {"en": "more than {n} entries", "mk": "повеќе од {n} елементи"},
    "limit.matrix": {"en": "matrix larger than {n}×{n}", "mk": "матрица поголема од {n}×{n}"},
    "limit.input": {"en": "input longer than {n} characters", "mk": "внес подолг од {n} знаци"},
    "limit.stdin": {"en": "input from stdin larger than {n} characters",
                    "mk": "внесот од стандардниот влез е поголем од {n} знаци"},
    "limit.file": {"en": "file '{path}' larger than {n} bytes", "mk": "датотеката '{path}' е поголема од {n} бајти"},

    # ---- parser: reading input (parsing.read_input) and robocalc's own JSON
    "read.no_stdin": {"en": "cannot read standard input: there is none",
                      "mk": "не може да се прочита стандардниот влез: го нема"},
    "read.stdin_not_utf8": {"en": "cannot read standard input: not UTF-8 text",
                            "mk": "не може да се прочита стандардниот влез: не е UTF-8 текст"},
    "read.cannot_read": {"en": "cannot read '{path}': {reason}", "mk": "не може да се прочита '{path}': {reason}"},
    "read.not_regular": {"en": "cannot read '{path}': not a regular file (a pipe is read from stdin: -)",
                         "mk": "не може да се прочита '{path}': не е обична датотека (цевка се чита од stdin: -)"},
    "read.not_utf8": {"en": "cannot read '{path}': not UTF-8 text",
                      "mk": "не може да се прочита '{path}': не е UTF-8 текст"},
    "pick.not_solutions": {"en": "'{spelled}' picks a branch of robocalc's solutions JSON, but the input is not one",
                           "mk": "'{spelled}' избира гранка од JSON со решенија на robocalc, но внесот не е таков"},
    "pick.range_1": {"en": "'{spelled}': there is {n} solution(s), numbered from 1",
                     "mk": "'{spelled}': има {n} решение, со број 1"},
    "pick.range": {"en": "'{spelled}': there are {n} solution(s), numbered from 1",
                   "mk": "'{spelled}': има {n} решенија, нумерирани од 1"},
    "value.not_text": {"en": "expected text, got {type}", "mk": "се очекува текст, а е дадено {type}"},
    "value.not_text_or_list": {"en": "expected text or a list of numbers, got {type}",
                               "mk": "се очекува текст или листа од броеви, а е дадено {type}"},
    "value.not_number_or_text": {"en": "expected a number or text, got {type}",
                                 "mk": "се очекува број или текст, а е дадено {type}"},
    "value.not_axis_angle": {"en": "expected an axis and an angle, e.g. '[0,0,1], 90deg'",
                             "mk": "се очекуваат оска и агол, на пр. '[0,0,1], 90deg'"},
    "json.invalid": {"en": "invalid JSON: {reason}", "mk": "неважечки JSON: {reason}"},
    "json.no_value": {"en": 'a JSON object needs a "value" (as printed by robocalc --json)',
                      "mk": 'на JSON-објектот му треба "value" (како што печати robocalc --json)'},
    "json.solutions": {"en": "this JSON holds {n} solutions: pick one with -#N (stdin) or @file#N, e.g. -#1",
                       "mk": "овој JSON содржи {n} решенија: изберете едно со -#N (stdin) или @file#N, на пр. -#1"},
    "json.several_solutions": {"en": "this JSON holds several solutions: pick one with -#N (stdin) or @file#N, "
                                     "e.g. -#1",
                               "mk": "овој JSON содржи неколку решенија: изберете едно со -#N (stdin) или "
                                     "@file#N, на пр. -#1"},
    "json.not_single": {"en": "JSON of kind '{kind}' is not a single value",
                        "mk": "JSON од видот '{kind}' не е една вредност"},
    "json.unit": {"en": "unknown unit '{unit}' in JSON (deg or rad)",
                  "mk": "непозната единица '{unit}' во JSON (deg или rad)"},
    "json.not_finite": {"en": "{name} in the JSON value is not a finite number",
                        "mk": "{name} во JSON-вредноста не е конечен број"},
    "json.null": {"en": "the JSON value holds null (a number that was not finite)",
                  "mk": "JSON-вредноста содржи null (број што не бил конечен)"},
    "json.not_a_number": {"en": "expected a number in the JSON value, got {got!r}",
                          "mk": "се очекува број во JSON-вредноста, а е дадено {got!r}"},
    "json.not_a_list": {"en": "expected a list of numbers in the JSON value",
                        "mk": "се очекува листа од броеви во JSON-вредноста"},
    "json.not_a_matrix": {"en": "expected a matrix (list of rows of numbers) in the JSON value",
                          "mk": "се очекува матрица (листа од редови со броеви) во JSON-вредноста"},
    "json.axis_angle_not_vector": {"en": 'an axis-angle value is not a vector (use its "axis")',
                                   "mk": 'вредноста оска-агол не е вектор (земете ја нејзината "axis")'},
    "json.not_axis_angle": {"en": 'expected {{"axis": [...], "angle": ...}} in the JSON value',
                            "mk": 'се очекува {{"axis": [...], "angle": ...}} во JSON-вредноста'},

    # ---- parser: shapes of vectors and matrices
    "shape.row_1": {"en": "row {row} has 1 entry, expected {want}",
                    "mk": "редот {row} има 1 елемент, а се очекуваат {want}"},
    "shape.row": {"en": "row {row} has {n} entries, expected {want}",
                  "mk": "редот {row} има {n} елементи, а се очекуваат {want}"},
    "shape.not_a_vector": {"en": "expected a vector, got a {rows}×{cols} matrix",
                           "mk": "се очекува вектор, а е дадена матрица {rows}×{cols}"},
    "shape.entries": {"en": "expected {want} entries, got {got}",
                      "mk": "се очекуваат {want} елементи, а се дадени {got}"},
    "shape.matrix": {"en": "expected a {want} matrix, got {rows}×{cols}",
                     "mk": "се очекува матрица {want}, а е дадена {rows}×{cols}"},

    # ---- command line: reading matrices (robocalc/cli/read.py)
    "rotation.not_rotation": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(rounding tolerance {tol:g}; --force goes on with the nearest rotation)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција на заокружување {tol:g}; --force продолжува со најблиската ротација)"},
    "rotation.not_rotation_singular": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(rounding tolerance {tol:g}; singular, cannot be repaired)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција на заокружување {tol:g}; сингуларна, не може да се поправи)"},
    "rotation.shape": {"en": "a 3x3 rotation matrix (or a 4x4 transform) is needed, got {shape}",
                       "mk": "потребна е ротациона матрица 3x3 (или трансформација 4x4), а е дадена {shape}"},
    "transform.last_row": {"en": "not a homogeneous transform: last row {row} is not [0 0 0 1]",
                           "mk": "не е хомогена трансформација: последниот ред {row} не е [0 0 0 1]"},

    # ---- command line: click's usage errors (robocalc/cli/__init__.py usage_note), English as click
    "cli.usage": {"en": "{text}", "mk": "{text}"},
    "cli.see_help": {"en": "{what} (see '{path} --help')", "mk": "{what} (видете '{path} --help')"},
    "cli.missing_argument": {"en": "Missing argument {name}.{extra}", "mk": "недостасува аргументот {name}{extra}"},
    "cli.missing_option": {"en": "Missing option {name}.{extra}", "mk": "недостасува опцијата {name}{extra}"},
    "cli.no_such_command": {"en": "No such command {name!r}.", "mk": "нема команда {name!r}"},
    "cli.no_such_command_suggest": {"en": "No such command {name!r}. Did you mean {suggestions}?",
                                    "mk": "нема команда {name!r} (дали мислевте на {suggestions}?)"},
    "cli.no_such_option": {"en": "No such option: {name}", "mk": "нема опција {name}"},
    "cli.no_such_option_possible": {"en": "No such option: {name} (Possible options: {options})",
                                    "mk": "нема опција {name} (можни опции: {options})"},
    "cli.extra_arguments": {"en": "Got unexpected extra argument(s) ({args})", "mk": "вишок аргументи ({args})"},
    "cli.unknown_option_suggest": {"en": "unknown option {name} (did you mean {suggestion}?)",
                                   "mk": "непозната опција {name} (дали мислевте на {suggestion}?)"},
    "cli.invalid_value": {"en": "Invalid value: {reason}", "mk": "неважечка вредност: {reason}"},
    "cli.invalid_value_for": {"en": "Invalid value for {name}: {reason}", "mk": "неважечка вредност за {name}: {reason}"},
    "cli.option_needs_value": {"en": "Option {name!r} requires an argument.", "mk": "опцијата {name!r} бара вредност"},
    "cli.option_takes_no_value": {"en": "Option {name!r} does not take a value.",
                                  "mk": "опцијата {name!r} не прима вредност"},

    # ---- orientation: Euler, RPY and Tait-Bryan angles (robocalc/core/euler.py)
    "euler.branch_proper_positive": {"en": "{mid} ∈ (0°, 180°)", "mk": "{mid} ∈ (0°, 180°)"},
    "euler.branch_proper_negative": {"en": "{mid} ∈ (−180°, 0°)", "mk": "{mid} ∈ (−180°, 0°)"},
    "euler.branch_tait_bryan_inner": {"en": "{mid} ∈ (−90°, 90°)", "mk": "{mid} ∈ (−90°, 90°)"},
    "euler.branch_tait_bryan_outer": {"en": "|{mid}| > 90°", "mk": "|{mid}| > 90°"},
    "euler.gimbal_lock": {"en": "{mid} = {locked:deg} (gimbal lock)",
                          "mk": "{mid} = {locked:deg} (сингуларитет на координатите)"},
    "euler.gimbal_family": {
        "en": "{combo} = {value:deg}: only the {kind:term} is determined ({mid} = {locked:deg}, gimbal lock); "
              "{free} set to 0",
        "mk": "{combo} = {value:deg}: определен е само {kind:term} ({mid} = {locked:deg}, сингуларитет на "
              "координатите); избрано е {free} = 0"},
    "term.sum": {"en": "sum", "mk": "збирот"},
    "term.difference": {"en": "difference", "mk": "разликата"},
    "euler.unknown_sequence": {"en": "unknown angle sequence {seq!r}: choose one of {choices}",
                               "mk": "непозната низа на агли {seq!r}: изберете една од {choices}"},
    "euler.unknown_axes": {"en": "axes must be 'moving' or 'fixed', not {axes!r}",
                           "mk": "оските се 'moving' (подвижни) или 'fixed' (неподвижни), а не {axes!r}"},
    "euler.three_angles": {"en": "three angles are needed, got shape {shape}",
                           "mk": "потребни се три агли, а е дадена форма {shape}"},
    "euler.rotation_shape": {"en": "a 3x3 rotation (or 4x4 transform) is needed, got shape {shape}",
                             "mk": "потребна е ротација 3x3 (или трансформација 4x4), а е дадена форма {shape}"},
    "euler.proper_not_tait_bryan": {"en": "{seq} is a proper Euler sequence, not Tait-Bryan",
                                    "mk": "{seq} е низа на Ојлерови агли, не на Тејт-Брајанови"},

    # ---- orientation: axis-angle and quaternions (robocalc/core/axis_angle.py, quaternion.py)
    "axis_angle.identity": {"en": "θ = 0", "mk": "θ = 0"},
    "axis_angle.identity_family": {"en": "θ = 0: the identity, every axis k gives it",
                                   "mk": "θ = 0: единична матрица, секоја оска k ја дава"},
    "axis_angle.branch": {"en": "k, θ", "mk": "k, θ"},
    "axis_angle.branch_negative": {"en": "−k, −θ", "mk": "−k, −θ"},
    "axis_angle.half_turn": {"en": "k, θ = 180°", "mk": "k, θ = 180°"},
    "axis_angle.half_turn_negative": {"en": "−k, θ = 180°", "mk": "−k, θ = 180°"},
    "quaternion.identity_family": {"en": "θ = 0 (identity): every axis k gives it; k = z shown",
                                   "mk": "θ = 0 (единична ротација): секоја оска k ја дава; прикажана е k = z"},
    "quaternion.shape": {"en": "a quaternion has 4 components [w, x, y, z], got shape {shape}",
                         "mk": "кватернионот има 4 компоненти [w, x, y, z], а е дадена форма {shape}"},
    "quaternion.zero": {"en": "the zero quaternion has no inverse and is not a rotation",
                        "mk": "нултиот кватернион нема инверзен и не е ротација"},
    "quaternion.zero_axis": {"en": "the rotation axis must not be the zero vector",
                             "mk": "оската на ротација не смее да биде нултиот вектор"},
    "quaternion.vector_shape": {"en": "a vector of 3 components is needed, got shape {shape}",
                                "mk": "потребен е вектор со 3 компоненти, а е дадена форма {shape}"},

    # ---- transforms and rotation checks (robocalc/core/transforms.py)
    "transform.unknown_axis": {"en": "unknown axis {axis!r}: use x, y, z, n, o or a",
                               "mk": "непозната оска {axis!r}: користете x, y, z, n, o или a"},
    "transform.axis_components": {"en": "an axis needs 3 components, got {n}",
                                  "mk": "за оската се потребни 3 компоненти, а се дадени {n}"},
    "transform.zero_axis": {"en": "the rotation axis is the zero vector", "mk": "оската на ротација е нултиот вектор"},
    "transform.point_coordinates": {"en": "a point needs 3 coordinates, got {n}",
                                    "mk": "за точката се потребни 3 координати, а се дадени {n}"},
    "transform.step_relative": {"en": "a step is relative to 'fixed' or 'moving', not {rel!r}",
                                "mk": "чекорот е во однос на 'fixed' (референтниот) или 'moving' (подвижниот) "
                                      "систем, а не {rel!r}"},
    "transform.not_4x4": {"en": "a homogeneous transform is 4x4, got {shape}",
                          "mk": "хомогената трансформација е 4x4, а е дадена {shape}"},
    "transform.last_row_is": {"en": "not a homogeneous transform: last row is {row}, not [0 0 0 1]",
                              "mk": "не е хомогена трансформација: последниот ред е {row}, а не [0 0 0 1]"},
    "transform.last_row_replaced": {"en": "last row replaced by [0 0 0 1]",
                                    "mk": "последниот ред е заменет со [0 0 0 1]"},
    "transform.apply_shape": {"en": "apply needs a 3x3 or 4x4 matrix, got {shape}",
                              "mk": "за apply е потребна матрица 3x3 или 4x4, а е дадена {shape}"},
    "transform.point_shape": {"en": "a point has 3 coordinates (or 4 homogeneous), got {n}",
                              "mk": "точката има 3 координати (или 4 хомогени), а се дадени {n}"},
    "rotation.not_3x3": {"en": "a rotation matrix is 3x3, got {shape}",
                         "mk": "ротационата матрица е 3x3, а е дадена {shape}"},
    "rotation.non_finite": {"en": "the matrix has non-finite entries", "mk": "матрицата има бесконечни елементи"},
    "rotation.not_rotation_at": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(tolerance {tol:g}; --force goes on with the nearest rotation)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција {tol:g}; --force продолжува со најблиската ротација)"},
    "rotation.not_rotation_singular_at": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(tolerance {tol:g}; singular, cannot be repaired)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција {tol:g}; сингуларна, не може да се поправи)"},
    "rotation.nearest": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(tolerance {tol:g}); using the nearest rotation (SVD)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција {tol:g}); се користи најблиската ротација (SVD)"},
    "rotation.nearest_reflection": {
        "en": "not a rotation matrix: orthonormality error ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(tolerance {tol:g}); using the nearest rotation (SVD), which is far from the input: "
              "det < 0 (a reflection)",
        "mk": "не е ротациона матрица: грешка на ортонормираност ‖RᵀR−I‖ = {err:.3g}, det = {det:.6g} "
              "(толеранција {tol:g}); се користи најблиската ротација (SVD), која е далеку од внесената: "
              "det < 0 (рефлексија)"},

    # ---- coordinates and pose (robocalc/core/coordinates.py, pose.py)
    "coords.cartesian": {"en": "p_x, p_y, p_z", "mk": "p_x, p_y, p_z"},
    "coords.r_zero": {"en": "r = 0", "mk": "r = 0"},
    "coords.r_positive": {"en": "r ≥ 0", "mk": "r ≥ 0"},
    "coords.r_negative": {"en": "r < 0 (α + 180°)", "mk": "r < 0 (α + 180°)"},
    "coords.cylindrical_on_axis": {"en": "r = 0 (point on the z-axis): α is arbitrary",
                                   "mk": "r = 0 (точка на z-оската): α е произволен"},
    "coords.origin": {"en": "r = 0 (the origin): β and γ are arbitrary",
                      "mk": "r = 0 (координатниот почеток): β и γ се произволни"},
    "coords.on_z_axis": {"en": "on the z-axis", "mk": "на z-оската"},
    "coords.on_z_axis_free": {"en": "point on the z-axis: {free} is arbitrary",
                              "mk": "точка на z-оската: {free} е произволен"},
    "coords.beta_positive": {"en": "β > 0", "mk": "β > 0"},
    "coords.beta_negative": {"en": "β < 0, γ + 180°", "mk": "β < 0, γ + 180°"},
    "coords.arm_branch": {"en": "{shoulder}, {elbow}", "mk": "{shoulder}, {elbow}"},
    "coords.front": {"en": "front", "mk": "напред"},
    "coords.back": {"en": "back", "mk": "назад"},
    "coords.elbow_up": {"en": "elbow up", "mk": "лактот горе"},
    "coords.elbow_down": {"en": "elbow down", "mk": "лактот долу"},
    "coords.elbow_stretched": {"en": "elbow stretched", "mk": "лактот испружен"},
    "coords.elbow_folded": {"en": "elbow folded", "mk": "лактот свиткан"},
    "coords.at_shoulder": {"en": "at the shoulder, elbow folded", "mk": "во рамото, лактот свиткан"},
    "coords.at_shoulder_family": {"en": "wrist point at the shoulder: θ1 and θ2 are arbitrary, θ3 = 180°",
                                  "mk": "точката е во рамото: θ1 и θ2 се произволни, θ3 = 180°"},
    "coords.point_size": {"en": "a point has 3 coordinates, got {n}",
                          "mk": "точката има 3 координати, а се дадени {n}"},
    "coords.link_lengths": {"en": "link lengths a2, a3 must be positive",
                            "mk": "должините на сегментите a2, a3 мора да бидат позитивни"},
    "coords.overflow": {"en": "the numbers overflow (lengths too large for double precision): use smaller inputs",
                        "mk": "пречекорување на бројките (должините се преголеми за двојна прецизност): "
                              "внесете помали вредности"},
    "coords.out_of_reach": {"en": "point out of reach: distance {dist:.6g} from the shoulder, reach is "
                                  "[{low:.6g}, {high:.6g}]",
                            "mk": "точката е надвор од дофатот: растојание {dist:.6g} од рамото, дофатот е "
                                  "[{low:.6g}, {high:.6g}]"},
    "coords.sys.cartesian": {"en": "cartesian coordinates", "mk": "правоаголните координати"},
    "coords.sys.cylindrical": {"en": "cylindrical coordinates", "mk": "цилиндричните координати"},
    "coords.sys.spherical": {"en": "spherical coordinates", "mk": "сферните координати"},
    "coords.sys.anthropomorphic": {"en": "anthropomorphic coordinates", "mk": "антропоморфните координати"},
    "coords.named": {"en": "{system} ({names})", "mk": "{system} ({names})"},
    "coords.give": {"en": "give the {system}, or --inverse P", "mk": "дајте ги {system} или --inverse P"},
    "coords.not_both": {"en": "give either the coordinates (forward) or --inverse P, not both",
                        "mk": "дајте ги или координатите (директна задача) или --inverse P, не двете"},
    "coords.position_size": {"en": "a position has 3 coordinates (or give a 4x4 matrix), got {n}",
                             "mk": "позицијата има 3 координати (или дајте матрица 4x4), а се дадени {n}"},
    "coords.unknown_system": {"en": "unknown coordinate system {system!r}: use {choices}",
                              "mk": "непознат координатен систем {system!r}: користете {choices}"},
    "pose.decompose_alone": {"en": "--decompose takes only the pose matrix",
                             "mk": "--decompose прима само матрица на положбата"},
    "pose.give": {"en": "give the position coordinates (and --orient R), or --decompose T",
                  "mk": "дајте ги координатите на позицијата (и --orient R) или --decompose T"},
    "pose.seq_with_angles": {"en": "--seq and --angles go together (e.g. --seq zyz --angles 30,45,60)",
                             "mk": "--seq и --angles одат заедно (на пр. --seq zyz --angles 30,45,60)"},
    "pose.orientation_once": {"en": "give the orientation once: --orient R or --seq/--angles",
                              "mk": "ориентацијата дајте ја еднаш: --orient R или --seq/--angles"},

    # ---- frames: checks, completion, chains (robocalc/core/frames.py, robocalc/cli/frame.py)
    "frame.shape_check": {"en": "a frame is 4x4 (or 3x4, 3x3), got {shape}",
                          "mk": "координатниот систем е матрица 4x4 (или 3x4, 3x3), а е дадена {shape}"},
    "frame.shape": {"en": "a frame is 4x4 (or 3x3), got {shape}",
                    "mk": "координатниот систем е матрица 4x4 (или 3x3), а е дадена {shape}"},
    "frame.position_unknown": {"en": "the position column p cannot be found from the frame conditions (2.20)",
                               "mk": "позициската колона p не може да се најде од условите (2.20)"},
    "frame.last_row": {"en": "the last row of a frame is [0 0 0 1], got {row}",
                       "mk": "последниот ред на координатниот систем е [0 0 0 1], а е даден {row}"},
    "frame.entry_range": {"en": "entry ({row},{col}) = {value:g}: every entry of a rotation part lies in [−1, 1] "
                                "(its columns are unit vectors)",
                          "mk": "елементот ({row},{col}) = {value:g}: секој елемент на ротацискиот дел е во "
                                "[−1, 1] (неговите колони се единични вектори)"},
    "frame.no_termination": {"en": "frame completion did not terminate",
                             "mk": "дополнувањето на матрицата не заврши"},
    "frame.too_few": {"en": "too few known entries: {n} unknown(s) remain with a continuum of solutions; "
                            "give more entries",
                      "mk": "премалку познати елементи: остануваат {n} непознати со бесконечно многу решенија; "
                            "дајте повеќе елементи"},
    "frame.no_completion": {"en": "no orthonormal completion exists for the given entries",
                            "mk": "не постои ортонормирано дополнување за дадените елементи"},
    "frame.only_left_handed": {"en": "only left-handed completions exist (det −1); --left-handed shows them",
                               "mk": "постојат само левоориентирани дополнувања (det −1); --left-handed ги прикажува"},
    "frame.rows_differ": {"en": "the rows of the matrix have different lengths",
                          "mk": "редовите на матрицата имаат различни должини"},
    "frame.singular_chain": {"en": "a matrix in the chain is singular (not invertible)",
                             "mk": "матрица во низата е сингуларна (нема инверзна)"},
    "frame.chain_one_unknown": {"en": "the chain equation needs exactly one unknown",
                                "mk": "равенката на низата треба да има точно една непозната"},
    "frame.equation_factor": {"en": "cannot read {token!r} in the equation: use names like T0H, inv(THK)",
                              "mk": "не може да се прочита {token!r} во равенката: користете имиња како T0H, inv(THK)"},
    "frame.empty_side": {"en": "an empty side in the equation", "mk": "празна страна во равенката"},
    "frame.one_equals": {"en": "the equation needs exactly one '=': e.g. 'T0H * THK = T0P * TPK'",
                         "mk": "равенката треба да има точно едно '=': на пр. 'T0H * THK = T0P * TPK'"},
    "frame.let": {"en": "--let needs NAME=MATRIX, got {item!r}", "mk": "--let бара ИМЕ=МАТРИЦА, а е дадено {item!r}"},
    "frame.unknowns": {"en": "exactly one matrix must be unknown; unknown: {names}",
                       "mk": "точно една матрица мора да биде непозната; непознати: {names}"},
    "frame.no_unknowns": {"en": "exactly one matrix must be unknown; unknown: none",
                          "mk": "точно една матрица мора да биде непозната; непознати: нема"},
    "frame.unknown_once": {"en": "the unknown {name} must appear once",
                           "mk": "непознатата {name} мора да се појави еднаш"},

    # ---- command line: reading values and motion steps (robocalc/cli/read.py)
    "read.needs_values": {"en": "{what} needs {n} values, got {got}: {args}",
                          "mk": "за {what} се потребни {n} вредности, а се дадени {got}: {args}"},
    "read.what_point": {"en": "a point", "mk": "точка"},
    "read.drop_w": {"en": "a homogeneous column [x, y, z, {w}]: drop the last {w} and give the 3 coordinates",
                    "mk": "хомогена колона [x, y, z, {w}]: испуштете го последното {w} и дајте ги 3-те координати"},
    "read.what_homogeneous_point": {"en": "a homogeneous point", "mk": "хомогена точка"},
    "read.what_trans": {"en": "trans", "mk": "trans"},
    "read.unbalanced_paren": {"en": "unbalanced ')' in {text!r}", "mk": "неизбалансирана ')' во {text!r}"},
    "read.unbalanced": {"en": "unbalanced brackets in {text!r}", "mk": "неизбалансирани загради во {text!r}"},
    "read.homogeneous_shape": {"en": "a homogeneous transform is 4x4 (or a 3x3 rotation), got {shape}",
                               "mk": "хомогената трансформација е 4x4 (или ротација 3x3), а е дадена {shape}"},
    "read.step": {"en": "cannot read the step {text!r}: write rot(z,90), trans(4,-3,7) or moving:rot(a,-90)",
                  "mk": "не може да се прочита чекорот {text!r}: напишете rot(z,90), trans(4,-3,7) или "
                        "moving:rot(a,-90)"},
    "read.step_trans": {"en": "trans needs 3 values (dx, dy, dz), got {n} in {text!r}",
                        "mk": "за trans се потребни 3 вредности (dx, dy, dz), а се дадени {n} во {text!r}"},
    "read.step_rot": {"en": "rot needs (axis, angle) or (axis, angle, point), got {n} in {text!r}",
                      "mk": "за rot се потребни (оска, агол) или (оска, агол, точка), а се дадени {n} во {text!r}"},
    "read.step_axis_moving": {"en": "{axis} is an axis of the moving frame; write {rel}:rot({other},...) or "
                                    "rot({axis},...) without the prefix",
                              "mk": "{axis} е оска на подвижниот систем; напишете {rel}:rot({other},...) или "
                                    "rot({axis},...) без префиксот"},
    "read.step_axis_fixed": {"en": "{axis} is an axis of the fixed frame; write {rel}:rot({other},...) or "
                                   "rot({axis},...) without the prefix",
                             "mk": "{axis} е оска на референтниот систем; напишете {rel}:rot({other},...) или "
                                   "rot({axis},...) без префиксот"},
    "read.step_axis_unknown": {"en": "unknown axis {axis!r} in {text!r}: an axis is x, y, z, n, o, a or a vector "
                                     "such as [1,1,0]",
                               "mk": "непозната оска {axis!r} во {text!r}: оска е x, y, z, n, o, a или вектор "
                                     "како [1,1,0]"},
    "read.step_unknown": {"en": "unknown step {name!r} in {text!r}: use rot(...) or trans(...)",
                          "mk": "непознат чекор {name!r} во {text!r}: користете rot(...) или trans(...)"},
    "read.step_mixed": {"en": "{text!r} mixes a product (·, *) with a list of steps: write either the product in "
                              "matrix order, rot(y,90)·trans(1,0,0), or the steps in time order, "
                              "'trans(1,0,0) rot(y,90)'",
                        "mk": "{text!r} меша производ (·, *) со листа од чекори: напишете или производ по редот на "
                              "матриците, rot(y,90)·trans(1,0,0), или чекори по временски редослед, "
                              "'trans(1,0,0) rot(y,90)'"},
    "read.no_steps": {"en": "no steps given: e.g. robocalc chain 'rot(z,90)' 'trans(4,-3,7)'",
                      "mk": "не се дадени чекори: на пр. robocalc chain 'rot(z,90)' 'trans(4,-3,7)'"},
    "read.seq_required": {"en": "--seq is required here (one of zxz xyx yzy zyz xzx yxy xyz yzx zxy xzy zyx yxz)",
                          "mk": "тука е потребно --seq (едно од zxz xyx yzy zyz xzx yxy xyz yzx zxy xzy zyx yxz)"},
    "read.param_syntax": {"en": "--param needs name=value, got {part!r}",
                          "mk": "--param бара име=вредност, а е дадено {part!r}"},
    "read.param_name": {"en": "--param: {name!r} is not a length name", "mk": "--param: {name!r} не е име на должина"},
    "read.give_robot": {"en": "give a robot (see 'robocalc robots'), a .toml file, or --dh 'θ d a α; ...'",
                        "mk": "дајте робот (видете 'robocalc robots'), датотека .toml или --dh 'θ d a α; ...'"},
    "read.convention": {"en": "--convention applies to an inline --dh table; a robot file sets its own",
                        "mk": "--convention важи за табела дадена со --dh; датотеката на роботот си ја задава своја"},
    "read.forced": {"en": "--force: {what}", "mk": "--force: {what}"},
    "limit.overflow": {"en": "the numbers overflow (a value is too large for double precision, ~1.8e308): "
                             "use smaller inputs",
                       "mk": "пречекорување на бројките (вредност е преголема за двојна прецизност, ~1.8e308): "
                             "внесете помали вредности"},

    # ---- command line: orientation, transforms, quaternions, the bank (robocalc/cli/*.py)
    "rotation.tait_bryan_for_euler": {"en": "{seq} is a Tait-Bryan sequence: use 'robocalc angles R --seq {fixed}'",
                                      "mk": "{seq} е низа на Тејт-Брајанови агли: користете "
                                            "'robocalc angles R --seq {fixed}'"},
    "rotation.unknown_kind": {"en": "unknown kind {kind!r}: choose one of {choices}",
                              "mk": "непознат вид {kind!r}: изберете еден од {choices}"},
    "rotation.extra_arguments": {"en": "unexpected extra argument(s) {args!r}", "mk": "вишок аргументи {args!r}"},
    "transform.zero_direction": {"en": "the zero vector has no direction", "mk": "нултиот вектор нема правец"},
    "transform.homogeneous_point_options": {
        "en": "a point of 4 entries is already homogeneous: drop --w, --direction and --unit",
        "mk": "точка со 4 елементи е веќе хомогена: изоставете ги --w, --direction и --unit"},
    "transform.w_with_point": {"en": "--w goes with a 3-coordinate point; a point of 4 entries is already "
                                     "homogeneous (its last entry is w)",
                               "mk": "--w оди со точка од 3 координати; точка со 4 елементи е веќе хомогена "
                                     "(нејзиниот последен елемент е w)"},
    "transform.point_not_3x3": {"en": "--point gives a 4x4 transform; drop --3x3",
                                "mk": "--point дава трансформација 4x4; изоставете го --3x3"},
    "transform.default_frame": {"en": "--default is fixed or moving", "mk": "--default е fixed или moving"},
    "transform.axis_angle_to_matrix": {"en": "k and θ go with --to-matrix: robocalc axis-angle --to-matrix 1,1,0 30",
                                       "mk": "k и θ одат со --to-matrix: robocalc axis-angle --to-matrix 1,1,0 30"},
    "quaternion.mul_two": {"en": "quat mul needs at least two quaternions",
                           "mk": "за quat mul се потребни барем два кватерниони"},
    "exercise.type": {"en": "--type is exercise or example, not {type!r}",
                      "mk": "--type е exercise (задача) или example (пример), а не {type!r}"},
    "exercise.cannot_write": {"en": "cannot write {path}: {reason}", "mk": "не може да се запише {path}: {reason}"},

    # ---- differential motion (robocalc/core/differential.py)
    "differential.vector3": {"en": "{what} needs 3 components (x, y, z), got {n}",
                             "mk": "за {what} се потребни 3 компоненти (x, y, z), дадени се {n}"},
    "differential.not_skew": {
        "en": "Δ is not skew-symmetric: its rotation part is off by {residual:.3g} (rounding allows {tol:.2g}); "
              "not a differential motion, or a misprinted entry",
        "mk": "Δ не е кососиметрична: ротацискиот дел отстапува за {residual:.3g} (заокружувањето дозволува "
              "{tol:.2g}); не е диференцијално движење или има печатна грешка во некој елемент"},
    "differential.last_row": {"en": "the last row of Δ and dT should be [0 0 0 0]; it is off by {residual:.3g}",
                              "mk": "последниот ред на Δ и dT треба да е [0 0 0 0]; отстапува за {residual:.3g}"},
    "differential.misprint": {
        "en": "{entry} = {given:.6g}: a differential motion needs {value:.4g} there (the other entries agree on it); "
              "a misprint? d and δ are read with it corrected",
        "mk": "{entry} = {given:.6g}: за диференцијално движење таму треба {value:.4g} (другите елементи се "
              "согласни); печатна грешка? d и δ се читаат со поправениот елемент"},
    "differential.rounded_frame": {
        "en": "T is orthonormal only to {err:.2g} (rounded entries): (3.69) and T⁻¹·Δ·T differ by up to "
              "{difference:.2g}; the result is (3.69)",
        "mk": "T е ортонормирана само до {err:.2g} (заокружени елементи): (3.69) и T⁻¹·Δ·T се разликуваат до "
              "{difference:.2g}; резултатот е според (3.69)"},
    "differential.not_small": {
        "en": "|δ| = {angle:.3g} rad is not small: the first-order R(k, dθ) (3.50) is off the exact rotation "
              "by up to {error:.2g}",
        "mk": "|δ| = {angle:.3g} rad не е мала: диференцијалната ротација R(k, dθ) (3.50) од прв ред отстапува "
              "од точната ротација до {error:.2g}"},
    "differential.singular_frame": {"en": "T is singular: it has no inverse, so Δ = dT·T⁻¹ cannot be formed",
                                    "mk": "T е сингуларна: нема инверзна матрица, па Δ = dT·T⁻¹ не може да се пресмета"},
    # ---- joint rates (robocalc/core/joint_rates.py)
    "rates.negative_damping": {"en": "the damping λ must be ≥ 0, not {damping}",
                               "mk": "пригушувањето λ мора да биде ≥ 0, а не {damping}"},
    "rates.singular": {
        "en": "singular configuration: rank J = {rank} < {full} (det J = 0, §3.11): {cause}; J⁻¹ (3.119) does "
              "not exist — --damped gives a damped least-squares answer",
        "mk": "сингуларна конфигурација: ранг J = {rank} < {full} (det J = 0, §3.11): {cause}; J⁻¹ (3.119) не "
              "постои — --damped дава решение со пригушени најмали квадрати"},
    "rates.cause_collinear": {"en": "the axes of {a} and {b} are collinear (the motion of one cancels the other's)",
                              "mk": "оските на {a} и {b} се колинеарни (движењето на едниот го поништува движењето "
                                    "на другиот)"},
    "rates.cause_joints": {"en": "a motion of {joints} together moves the hand nowhere",
                           "mk": "заедничко движење на {joints} не ја поместува раката"},
    "rates.cause_lost": {"en": "the hand cannot move in one direction of {rows}",
                         "mk": "раката не може да се движи во една насока на {rows}"},
    "rates.near_singular": {
        "en": "near a singular configuration: condition number {cond:.4g} > {limit:g}; the rates are large and "
              "sensitive (--damped for damped least squares)",
        "mk": "близу сингуларна конфигурација: условен број {cond:.4g} > {limit:g}; брзините на зглобовите се "
              "големи и чувствителни (--damped за пригушени најмали квадрати)"},
    "rates.damped": {
        "en": "damped least squares q̇ = Jᵀ(JJᵀ + λ²I)⁻¹·[v; ω] with λ = {damping:.4g} (σ_min = {sigma:.4g})",
        "mk": "пригушени најмали квадрати q̇ = Jᵀ(JJᵀ + λ²I)⁻¹·[v; ω] со λ = {damping:.4g} (σ_min = {sigma:.4g})"},
    "rates.not_damped": {"en": "--damped: λ = 0, the configuration is not near a singularity (condition number "
                                 "{cond:.4g} ≤ {limit:g}); the exact inverse is used",
                           "mk": "--damped: λ = 0, конфигурацијата не е близу сингуларитет (условен број {cond:.4g} ≤ "
                                 "{limit:g}); се користи точната инверзна матрица"},
    "rates.redundant": {
        "en": "{n} joints, {m} rows: redundant arm, q̇ = Jᵀ(JJᵀ)⁻¹·[v; ω] gives the smallest rates (not (3.135))",
        "mk": "{n} зглобови, {m} редови: редуваност, q̇ = Jᵀ(JJᵀ)⁻¹·[v; ω] ги дава најмалите брзини (не (3.135))"},
    "rates.residual": {"en": "the twist is met only approximately: ‖J·q̇ − [v; ω]‖ = {residual:.4g}",
                       "mk": "просторната брзина е постигната само приближно: ‖J·q̇ − [v; ω]‖ = {residual:.4g}"},
    "rates.dropped_rows": {
        "en": "the deleted rows {rows} (3.134) are not controlled: there J·q̇ differs from the twist asked (--steps)",
        "mk": "избришаните редови {rows} (3.134) не се управуваат: таму J·q̇ се разликува од бараната просторна брзина "
              "(--steps)"},
    "rates.n_values": {"en": "{what}: {n} values needed, got {got}", "mk": "{what}: потребни се {n} вредности, дадени се {got}"},
    "rates.what_q": {"en": "the joint values of {robot}", "mk": "вредностите на зглобовите на {robot}"},
    "rates.what_qdot": {"en": "the joint rates of {robot}", "mk": "брзините на зглобовите на {robot}"},
    "rates.what_twist": {"en": "the twist [vx vy vz ωx ωy ωz]", "mk": "просторната брзина [vx vy vz ωx ωy ωz]"},
    "rates.twist_values": {"en": "give the twist as 6 values [vx vy vz ωx ωy ωz] or the {n} rows kept, got {got}",
                           "mk": "дадете ја просторната брзина со 6 вредности [vx vy vz ωx ωy ωz] или со {n}-те "
                                 "задржани редови, дадени се {got}"},
    "rates.dh_values_only": {"en": "with --dh give only the joint values and the rates",
                             "mk": "со --dh дајте ги само вредностите и брзините на зглобовите"},
    "rates.give_values": {"en": "give the joint values of {robot} ({names}) and the rates",
                          "mk": "дајте ги вредностите на зглобовите на {robot} ({names}) и брзините"},
    "rates.no_exact_damped": {"en": "--exact is not offered with --damped or --damping (λ comes from the numbers: "
                                    "a numeric method)",
                              "mk": "--exact не е достапно со --damped или --damping (λ доаѓа од бројките: "
                                    "нумерички метод)"},
    "rates.no_exact_equations": {"en": "--exact is not offered with --method equations (example 3.16's equations "
                                       "are evaluated in numbers; --method jacobian gives the exact J⁻¹·[v; ω])",
                                 "mk": "--exact не е достапно со --method equations (равенките од примерот 3.16 се "
                                       "пресметуваат со бројки; --method jacobian дава точно J⁻¹·[v; ω])"},
    "rates.equations_frame": {"en": "--method equations takes the twist in the base frame (--frame base)",
                              "mk": "--method equations ја зема просторната брзина во основниот систем (--frame base)"},
    "rates.method": {"en": "--method is jacobian or equations, not {method!r}",
                     "mk": "--method е jacobian или equations, а не {method!r}"},
    "rates.equations_robot": {"en": "--method equations is example 3.16's 6R arm (simple-6r, no base or tool), not {robot}",
                              "mk": "--method equations е за роботската рака 6R од примерот 3.16 (simple-6r, без "
                                    "основа и алат), а не за {robot}"},
    "rates.equation_singular": {"en": "the equations of example 3.16 divide by {which} = 0 here",
                                "mk": "равенките од примерот 3.16 тука делат со {which} = 0"},

    # ---- Jacobians (robocalc/core/jacobian.py, analytic_jacobian.py, mapping.py; issue 10)
    "jacobian.unknown_frame": {"en": "unknown frame '{frame}' for the Jacobian (choose {choices})",
                               "mk": "непознат координатен систем '{frame}' за Јакобијанот (изберете {choices})"},
    "jacobian.singular": {"en": "singular configuration: rank J = {rank} < {full} (det J = 0, §3.11)",
                          "mk": "сингуларна конфигурација: ранг J = {rank} < {full} (det J = 0, §3.11)"},
    "jacobian.near_singular": {"en": "near a singular configuration: condition number {cond:.4g} > {limit:g}",
                               "mk": "близу сингуларна конфигурација: условен број {cond:.4g} > {limit:g}"},
    "jacobian.unknown_row": {"en": "unknown row '{row}' of D (rows: {choices}; also vx…vz, rx…rz, deltax…deltaz, wx…wz)",
                             "mk": "непознат ред '{row}' на D (редови: {choices}; и vx…vz, rx…rz, deltax…deltaz, wx…wz)"},
    "jacobian.repeated_row": {"en": "row '{row}' is picked twice", "mk": "редот '{row}' е избран двапати"},
    "jacobian.rates_singular": {
        "en": "{seq} angles are singular here ({which} of the middle angle = 0 at {angle:deg}): E_R (3.39) does not "
              "exist, the analytic Jacobian is undefined (a singularity of the representation, not of the arm)",
        "mk": "аглите {seq} се сингуларни тука ({which} од средниот агол = 0 при {angle:deg}): E_R (3.39) не "
              "постои, аналитичкиот Јакобијан не е дефиниран (сингуларитет на претставувањето, не на раката)"},
    "jacobian.missing_values": {"en": "no value for {names} (give it with --at, e.g. --at {names}=...)",
                                "mk": "нема вредност за {names} (задајте ја со --at, на пр. --at {names}=...)"},
    "jacobian.not_finite": {"en": "the Jacobian entry ({row}, {col}) is not a finite real number at these values",
                            "mk": "елементот ({row}, {col}) на Јакобијанот не е конечен реален број за овие вредности"},

    # ---- frame motion (robocalc/core/frame_motion.py)
    "frame_motion.unknown_recipe": {"en": "unknown recipe '{recipe}' (choose {choices})",
                                    "mk": "непознат рецепт '{recipe}' (изберете {choices})"},
    "frame_motion.not_matrix": {"en": "J must be a matrix (rows of D, columns of the joints)",
                                "mk": "J мора да биде матрица (редови на D, колони на зглобовите)"},
    "frame_motion.too_many_rows": {
        "en": "J has {m} rows, more than the 6 of D (dx … δz), and dropping zero rows does not make it 6×n in one way",
        "mk": "J има {m} редови, повеќе од 6-те на D (dx … δz), а со отстранување нулти редови не се добива "
              "еднозначно матрица 6×n"},
    "frame_motion.zero_rows_dropped": {
        "en": "J has {m} rows: {k} zero row(s) dropped, a 6-row J was meant (the book prints exercise 3.5's J with 7 rows)",
        "mk": "J има {m} редови: отстранет(и) {k} нулти ред(ови), се мисли на J со 6 редови (книгата го печати J "
              "од задача 3.5 со 7 редови)"},
    "frame_motion.name_rows": {"en": "J has {m} rows: name them (of dx dy dz δx δy δz), as Example 3.15 drops δz",
                               "mk": "J има {m} редови: именувајте ги (од dx dy dz δx δy δz), како што пример 3.15 "
                                     "го испушта δz"},
    "frame_motion.rows_count": {"en": "J has {m} rows but {k} row names are given",
                                "mk": "J има {m} редови, а дадени се {k} имиња на редови"},
    "frame_motion.dq_count": {"en": "D_q has {got} values, J has {n} columns (one a joint)",
                              "mk": "D_q има {got} вредности, а J има {n} колони (по една за секој зглоб)"},
    "frame_motion.row_dropped": {
        "en": "row {row} is dropped, so it is 0 in D; J0·D_q gives {value:.4g} there",
        "mk": "редот {row} е испуштен, па во D е 0; J0·D_q таму дава {value:.4g}"},
    "frame_motion.book_given": {
        "en": "the book's recipe puts J·D_q straight into Δ: right if J is Paul's spatial Jacobian (d = v − ω × p); "
              "if J is the §3.7 Jacobian of the hand origin's velocity, recipe 'exact' moves the origin to "
              "({x:.6g}, {y:.6g}, {z:.6g}), up to {diff:.4g} away (δ × p; data precision {tol:.2g})",
        "mk": "рецептот од книгата го внесува J·D_q директно во Δ: точно ако J е просторниот Јакобијан на Paul "
              "(d = v − ω × p); ако J е Јакобијанот од §3.7 (брзина на почетокот на раката), рецептот 'exact' го "
              "поместува почетокот во ({x:.6g}, {y:.6g}, {z:.6g}), до {diff:.4g} подалеку (δ × p; прецизност "
              "на податоците {tol:.2g})"},
    "frame_motion.book_robot": {
        "en": "the book's recipe puts J0·D_q straight into Δ and counts δ × p twice: recipe 'exact' "
              "([[I, [p]×], [0, I]]·J0) moves the origin to ({x:.6g}, {y:.6g}, {z:.6g}), up to {diff:.4g} away "
              "(precision {tol:.2g})",
        "mk": "рецептот од книгата го внесува J0·D_q директно во Δ и δ × p го брои двапати: рецептот 'exact' "
              "([[I, [p]×], [0, I]]·J0) го поместува почетокот во ({x:.6g}, {y:.6g}, {z:.6g}), до {diff:.4g} "
              "подалеку (прецизност {tol:.2g})"},
    "frame_motion.exact_given": {
        "en": "J is read as the §3.7 Jacobian of the hand origin's velocity (d = J_v·D_q + p × δ); the book's recipe "
              "(J·D_q straight into Δ) moves the origin to ({x:.6g}, {y:.6g}, {z:.6g}), up to {diff:.4g} away "
              "(δ × p; data precision {tol:.2g})",
        "mk": "J се чита како Јакобијанот од §3.7 (брзина на почетокот на раката, d = J_v·D_q + p × δ); рецептот "
              "од книгата (J·D_q директно во Δ) го поместува почетокот во ({x:.6g}, {y:.6g}, {z:.6g}), до "
              "{diff:.4g} подалеку (δ × p; прецизност на податоците {tol:.2g})"},
    "frame_motion.exact_robot": {
        "en": "recipe 'exact': D from [[I, [p]×], [0, I]]·J0, so Δ·T moves the origin by J_v·D_q; the book's recipe "
              "(J0·D_q straight into Δ) gives ({x:.6g}, {y:.6g}, {z:.6g}), up to {diff:.4g} away (precision {tol:.2g})",
        "mk": "рецепт 'exact': D од [[I, [p]×], [0, I]]·J0, па Δ·T го поместува почетокот за J_v·D_q; рецептот од "
              "книгата (J0·D_q директно во Δ) дава ({x:.6g}, {y:.6g}, {z:.6g}), до {diff:.4g} подалеку "
              "(прецизност {tol:.2g})"},

    # ---- singularities (robocalc/core/singularities.py)
    "singular.always": {"en": "J is singular everywhere with these rows: rank {rank} < {full} for every configuration",
                        "mk": "J е сингуларна насекаде со овие редови: ранг {rank} < {full} за секоја конфигурација"},
    "singular.never": {"en": "{form} has no zero for real joint values: with these rows the arm has no singular "
                             "configuration (Example 3.17 keeps only the rows of the task, e.g. --rows dx,dy)",
                       "mk": "{form} нема нула за реални вредности на зглобовите: со овие редови раката нема "
                             "сингуларна конфигурација (Пример 3.17 ги задржува само редовите на задачата, на пр. --rows dx,dy)"},
    "singular.too_large": {"en": "det J of {n} rows is not expanded symbolically (no block structure): use --rows, "
                                 "or --at Q for the numbers at a configuration",
                           "mk": "det J со {n} редови не се пресметува симболички (нема блоковска структура): "
                                 "користете --rows, или --at Q за бројките при една конфигурација"},
    "singular.redundant": {"en": "more joints than rows: {k} joint motion(s) move the hand not at all at every "
                                 "configuration (redundancy)",
                           "mk": "повеќе зглобови од редови: {k} движење(а) на зглобовите не ја движат раката при "
                                 "секоја конфигурација (редуваност)"},
    "singular.mid_frame": {"en": "det J computed from J in frame {{{k}}} about its origin: det(blockdiag(R, R)·"
                                 "[[I, [r]×], [0, I]]) = 1, so the det is J0's, with entries in fewer joints",
                           "mk": "det J пресметана од J во координатниот систем {{{k}}} околу неговиот почеток: "
                                 "det(blockdiag(R, R)·[[I, [r]×], [0, I]]) = 1, па детерминантата е онаа на J0, "
                                 "со елементи во помалку зглобови"},

    # ---- statics and wrenches (robocalc/core/statics.py, wrench.py; issue 11)
    "statics.j_shape": {"en": "J must be a matrix (m×n), not of shape {shape}",
                        "mk": "J мора да биде матрица (m×n), а не со димензии {shape}"},
    "statics.n_values": {"en": "{what}: {n} values needed for a {shape} J, got {got}",
                         "mk": "{what}: потребни се {n} вредности за J {shape}, дадени се {got}"},
    "statics.what_wrench": {"en": "the wrench F = [Fx Fy Fz Mx My Mz] (one entry per row of J)",
                            "mk": "векторот на сили и моменти F = [Fx Fy Fz Mx My Mz] (по една вредност за секој ред на J)"},
    "statics.what_torques": {"en": "the joint torques τ (one per joint, a column of J)",
                             "mk": "вртливите моменти τ во зглобовите (по еден за секој зглоб, колона на J)"},
    "statics.singular": {
        "en": "singular J: rank {rank} < {full} (§3.11): {cause}; no unique wrench holds these torques "
              "(JᵀF = τ (4.171) has no inverse here)",
        "mk": "сингуларен J: ранг {rank} < {full} (§3.11): {cause}; ниеден единствен вектор на сили не ги "
              "држи овие моменти (JᵀF = τ (4.171) тука нема инверзија)"},
    "statics.singular_config": {
        "en": "J has rank {rank} < {full} here (a singular configuration): some wrenches need no joint torque, "
              "the structure holds them",
        "mk": "J тука има ранг {rank} < {full} (сингуларна конфигурација): некои сили и моменти не бараат "
              "вртлив момент во зглобовите, ги држи конструкцијата"},
    "statics.min_norm": {
        "en": "{m} wrench rows, {n} joints: F = J(JᵀJ)⁻¹·τ, the smallest wrench that needs these torques; "
              "any wrench F₀ with JᵀF₀ = 0 may be added (the structure holds it)",
        "mk": "{m} редови на F, {n} зглобови: F = J(JᵀJ)⁻¹·τ, најмалиот вектор на сили што ги бара овие моменти; "
              "може да се додаде кој било F₀ со JᵀF₀ = 0 (го држи конструкцијата)"},
    "statics.least_squares": {
        "en": "{m} wrench rows, {n} joints (redundant): F = (JJᵀ)⁻¹J·τ, least squares; the rest of τ moves "
              "the arm without moving the hand",
        "mk": "{m} редови на F, {n} зглобови (редуваност): F = (JJᵀ)⁻¹J·τ, најмали квадрати; остатокот од τ "
              "ја движи раката без да го помести нејзиниот крај"},
    "statics.residual": {"en": "no wrench needs exactly these torques: ‖JᵀF − τ‖ = {residual:.4g}",
                         "mk": "ниеден вектор на сили не ги бара точно овие моменти: ‖JᵀF − τ‖ = {residual:.4g}"},
    "statics.near_singular": {"en": "near a singular configuration: condition number {cond:.4g} > {limit:g}; the "
                                    "wrench is large and sensitive to τ",
                              "mk": "близу сингуларна конфигурација: условен број {cond:.4g} > {limit:g}; силите "
                                    "се големи и чувствителни на τ"},
    "wrench.frame_shape": {"en": "the frame B = [n o a p] must be 4×4 (or 3×4), not {shape}",
                           "mk": "координатниот систем B = [n o a p] мора да биде 4×4 (или 3×4), а не {shape}"},
    "wrench.n_values": {"en": "a wrench has 6 values [Fx Fy Fz Mx My Mz], got {got}",
                        "mk": "векторот на сили и моменти има 6 вредности [Fx Fy Fz Mx My Mz], дадени се {got}"},
    "wrench.rounded": {"en": "B is orthonormal only to {err:.2g} (‖RᵀR−I‖, det = {det:.6g}): rounded entries, used "
                             "as given; (4.180) and (ᴮJ)ᵀ differ by the rounding",
                       "mk": "B е ортонормирана само до {err:.2g} (‖RᵀR−I‖, det = {det:.6g}): заокружени елементи, "
                             "користени како што се; (4.180) и (ᴮJ)ᵀ се разликуваат за заокружувањето"},
    "wrench.not_orthonormal": {
        "en": "B = [n o a p] is not orthonormal (‖RᵀR−I‖ = {err:.3g} > {tol:g}, det = {det:.4g}): it is no frame; "
              "(4.180) projects on its columns as given, and (ᴮJ)ᵀ is not the same map",
        "mk": "B = [n o a p] не е ортонормирана (‖RᵀR−I‖ = {err:.3g} > {tol:g}, det = {det:.4g}): не е "
              "координатен систем; (4.180) проектира на нејзините колони како што се, а (ᴮJ)ᵀ не е истото "
              "пресликување"},
    "wrench.left_handed": {"en": "B is left-handed (det R = {det:.4g}, n × o = −a): not a proper frame; the "
                                 "projection (4.180) still runs",
                           "mk": "B е левоориентиран (det R = {det:.4g}, n × o = −a): не е правилен координатен "
                                 "систем; проекцијата (4.180) сепак се пресметува"},
    "wrench.singular_frame": {"en": "R of B is singular: (ᴮJ)ᵀ has no inverse, so (4.179) cannot be solved for ᴮF",
                              "mk": "R на B е сингуларна: (ᴮJ)ᵀ нема инверзна матрица, па (4.179) не може да се "
                                    "реши за ᴮF"},
    # ---- dynamics from D-H (robocalc/robots.py links, core/dynamics.py, newton_euler.py, simulate.py; issue 11)
    "robots.vector3": {"en": "{what}: expected a list of 3 numbers", "mk": "{what}: се очекува листа од 3 броја"},
    "robots.inertia_form": {"en": "{what}: expected [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] or a 3x3 list",
                            "mk": "{what}: се очекува [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] или листа 3x3"},
    "robots.inertia_symmetric": {"en": "{what}: the inertia matrix must be symmetric",
                                 "mk": "{what}: матрицата на инерција мора да биде симетрична"},
    "robots.links_count": {"en": "'links' must have one table per joint ({n}), got {got}",
                           "mk": "'links' мора да има по една табела за секој зглоб ({n}), дадени се {got}"},
    "robots.link_form": {"en": "link {i}: expected a table like {{mass = 1, com = [0, 0, 0]}}",
                         "mk": "крак {i}: се очекува табела како {{mass = 1, com = [0, 0, 0]}}"},
    "robots.link_unknown_keys": {"en": "link {i}: unknown key(s) {keys}", "mk": "крак {i}: непознати клучеви {keys}"},
    "robots.link_entry": {"en": "link {i} {entry}", "mk": "крак {i} {entry}"},
    "robots.link_about": {"en": "link {i}: about must be \"centroid\" or \"frame\", not {about!r}",
                          "mk": "крак {i}: about мора да биде \"centroid\" или \"frame\", а не {about!r}"},
    "robots.link_negative": {"en": "link {i}: {entry} must not be negative", "mk": "крак {i}: {entry} не смее да биде негативна"},
    "robots.link_inertia_physical": {
        "en": "link {i}: not a physical inertia tensor (a principal moment is negative)",
        "mk": "крак {i}: не е физички тензор на инерција (главен момент е негативен)"},
    "dynamics.no_links": {"en": "{robot} has no inertial data (masses, centres of mass, inertias): add [[links]] "
                                "to its robot file (format in robocalc/robots.py)",
                          "mk": "{robot} нема инерциски податоци (маси, тежишта, инерции): додајте [[links]] во "
                                "датотеката на роботот (форматот е во robocalc/robots.py)"},
    "dynamics.no_value": {"en": "{robot} has no value for {names}: give it with --param {first}=...",
                          "mk": "{robot} нема вредност за {names}: задајте ја со --param {first}=..."},
    "dynamics.convention": {"en": "the dynamics use the book's standard D-H (Paul's frames at the distal ends); "
                                  "{robot} is in the modified convention",
                            "mk": "динамиката ја користи стандардната D-H конвенција од книгата (Паулови "
                                  "координатни системи на крајот од краците); {robot} е во модифицираната"},
    "dynamics.u_zero_prismatic": {
        "en": "U{i}{j}{k} = 0 identically: joint {p} is prismatic and Q_trans·A·Q = 0, so ∂U{i}{p}/∂q vanishes "
              "for every later joint (example 4.6)",
        "mk": "U{i}{j}{k} = 0 идентично: зглобот {p} е транслаторен и Q_trans·A·Q = 0, па ∂U{i}{p}/∂q е нула за "
              "секој следен зглоб (пример 4.6)"},
    "dynamics.u_zero_later": {"en": "U{i}{j} = 0 for j > i (4.78): link {i} does not move with joint {j}",
                              "mk": "U{i}{j} = 0 за j > i (4.78): кракот {i} не се движи со зглобот {j}"},
    "dynamics.motor_model": {"en": "actuators: the book's diagonal model (4.115), G²·J_m·q̈_i added to τ_i",
                             "mk": "актуатори: моделот од книгата (4.115), G²·J_m·q̈_i се додава на τ_i"},
    "dynamics.not_pd": {"en": "M(q) is not positive definite here (smallest eigenvalue {value}): check the masses "
                              "and inertias",
                        "mk": "M(q) тука не е позитивно определена (најмала сопствена вредност {value}): проверете "
                              "ги масите и инерциите"},
    "dynamics.n_values": {"en": "{what}: {robot} has {n} joints ({names}), got {got} values",
                          "mk": "{what}: {robot} има {n} зглобови ({names}), дадени се {got} вредности"},
    "dynamics.state_parts": {"en": "--at takes Q;DQ;DDQ (or 3n values: q, q̇, q̈ one after the other), got {got} values",
                             "mk": "--at прима Q;DQ;DDQ (или 3n вредности: q, q̇, q̈ една по друга), дадени се {got} вредности"},
    "dynamics.state_parts_forward": {"en": "--at with --forward takes Q;DQ (or 2n values), got {got} values",
                                     "mk": "--at со --forward прима Q;DQ (или 2n вредности), дадени се {got} вредности"},
    "simulate.diverged": {"en": "the simulation left the finite numbers at step {k}: use a smaller --dt",
                          "mk": "симулацијата излезе од конечните броеви во чекорот {k}: користете помал --dt"},
    "simulate.steps": {"en": "at most {n} steps", "mk": "најмногу {n} чекори"},
    "simulate.dt": {"en": "--dt must be positive and finite", "mk": "--dt мора да биде позитивен и конечен"},

    # ---- Lagrangian dynamics from energies (robocalc/core/lagrange.py, dynamic_model.py, energy.py; issue 11)
    "lagrange.not_quadratic": {"en": "K is not a quadratic form ½q̇ᵀMq̇ in the rates: M is its Hessian, and V is what is left of τ − Mq̈ − G",
                               "mk": "K не е квадратна форма ½q̇ᵀMq̇ во брзините: M е нејзиниот Хесијан, а V е остатокот од τ − Mq̈ − G"},
    "lagrange.rates_in_M": {"en": "M or G depends on the rates: K or P is not of the form the standard model (4.67) assumes",
                            "mk": "M или G зависи од брзините: K или P не се од обликот што го претпоставува стандардниот модел (4.67)"},
    "lagrange.split": {"en": "unknown Coriolis split {given!r}: use one of {known}",
                       "mk": "непозната поделба на Кориолисовите членови {given!r}: користете една од {known}"},
    "lagrange.pd_drawn": {"en": "M > 0 checked at {n} seeded points, with {names} drawn in [{lo}, {hi}] (give them with --at for your values)",
                          "mk": "M > 0 е проверена во {n} точки, со {names} избрани во [{lo}, {hi}] (задајте ги со --at за ваши вредности)"},
    "lagrange.bounds_depend": {"en": "where λ_min and λ_max are extreme depends on the parameters: no closed form (give them with --at)",
                               "mk": "каде λ_min и λ_max се екстремни зависи од параметрите: нема затворен облик (задајте ги со --at)"},
    "lagrange.kc1_values": {"en": "the C_kij share no one parameter factor: give {names} with --at for k_c1",
                            "mk": "C_kij немаат заеднички параметарски множител: задајте {names} со --at за k_c1"},
    "energy.gravity": {"en": "unknown gravity direction {given!r}: use one of {known}",
                       "mk": "непознат правец на гравитацијата {given!r}: користете еден од {known}"},
    "energy.rotor": {"en": "unknown rotor model {given!r}: use one of {known}",
                     "mk": "непознат модел на роторот {given!r}: користете еден од {known}"},
    "energy.joint": {"en": "a joint is R or P, not {given!r}", "mk": "зглобот е R или P, не {given!r}"},
    "energy.body": {"en": "unknown body {given!r}: use one of {known}",
                    "mk": "непознато тело {given!r}: користете едно од {known}"},
    "energy.q_count": {"en": "the description has {n} links but {k} coordinates are named",
                       "mk": "описот има {n} сегменти, а се именувани {k} координати"},
    "energy.link_joint": {"en": "link {i} starts with its joint, R or P, not {word!r}",
                          "mk": "сегментот {i} почнува со зглобот, R или P, не {word!r}"},
    "energy.link_word": {"en": "link {i}: {word!r} is not KEY=VALUE (keys: {keys}) or a body ({bodies})",
                         "mk": "сегмент {i}: {word!r} не е КЛУЧ=ВРЕДНОСТ (клучеви: {keys}) или тело ({bodies})"},
    "energy.robot": {"en": "K and P from the links of {robot} through its frames: K = ½Σ(m_i v_ciᵀv_ci + ω_iᵀI_ciω_i) "
                           "(4.70), (4.74) with the actuators' ½G²J_m q̇_i² (4.92), P = −Σm_i gᵀ ⁰T_i r̄_i (4.110), "
                           "g = {g} from the file",
                     "mk": "K и P од сегментите на {robot} преку нивните координатни системи: K = ½Σ(m_i v_ciᵀv_ci + "
                           "ω_iᵀI_ciω_i) (4.70), (4.74) со ½G²J_m q̇_i² на погоните (4.92), P = −Σm_i gᵀ ⁰T_i r̄_i "
                           "(4.110), g = {g} од датотеката"},
    "energy.robot_alone": {"en": "--robot gives K and P itself: leave out --K, --P and --links",
                           "mk": "--robot сам ги дава K и P: изоставете ги --K, --P и --links"},

    # ---- trajectories: joint space (robocalc/core/trajectory.py, joint_polynomials.py; issue 12)
    "traj.zero_duration": {"en": "the motion takes no time: t_f must differ from t_0",
                           "mk": "движењето не трае: t_f мора да се разликува од t_0"},
    # ---- workspace (robocalc/core/workspace.py; issue 12, chapter 1 §1.12)
    "workspace.no_joint": {"en": "no joint named {names}: the joints are {known}",
                           "mk": "нема зглоб со име {names}: зглобовите се {known}"},
    "workspace.bad_range": {"en": "the range of {joint} must be finite, low to high",
                            "mk": "опсегот на {joint} мора да е конечен, од помала кон поголема вредност"},
    "workspace.method": {"en": "unknown sampling {given!r}: use one of {known}",
                         "mk": "непознато земање примероци {given!r}: користете едно од {known}"},
    "workspace.samples": {"en": "--samples must be between 1 and {n}, not {got}",
                          "mk": "--samples мора да е меѓу 1 и {n}, а не {got}"},
    "workspace.full_turn": {"en": "no limits in the robot file for {names}: sampled over a full turn (−180° to 180°)",
                            "mk": "нема граници во датотеката на роботот за {names}: земени се во цел круг (од −180° до 180°)"},
    "workspace.prismatic_default": {"en": "no limits in the robot file for the prismatic {joint}: sampled over the default range [{lo:g}, {hi:g}] (give another with --range {joint}=LO:HI)",
                                    "mk": "нема граници во датотеката на роботот за транслациониот {joint}: земен е во стандардниот опсег [{lo:g}, {hi:g}] (друг задајте со --range {joint}=LO:HI)"},
    "workspace.still": {"en": "the tip does not depend on {names} (a wrist without a tool offset): on the grid they are held at the middle of their ranges",
                        "mk": "врвот не зависи од {names} (дланка без поместување на алатот): на мрежата се држат на средината на опсегот"},
    "workspace.no_motion": {"en": "no joint moves the tip: the workspace is one point",
                            "mk": "ниту еден зглоб не го поместува врвот: работниот простор е една точка"},
    "workspace.annulus": {"en": "planar arm of revolute joints without limits: the reach from the first axis is exactly the annulus [{lo:.6g}, {hi:.6g}] = [max(0, 2·max aᵢ − Σaᵢ), Σaᵢ] (§1.12)",
                          "mk": "рамнинска рака со ротациони зглобови без граници: досегот од првата оска е точно прстенот [{lo:.6g}, {hi:.6g}] = [max(0, 2·max aᵢ − Σaᵢ), Σaᵢ] (§1.12)"},
    # ---- trajectories: Cartesian paths and Taylor's algorithm (robocalc/core/cartesian_path.py, taylor.py; issue 12)
    "cart.unknown_scaling": {"en": "unknown time scaling {got!r}: use one of {known}",
                             "mk": "непознато временско скалирање {got!r}: користете едно од {known}"},
    "cart.unknown_method": {"en": "unknown method {got!r}: use one of {known}",
                            "mk": "непознат метод {got!r}: користете еден од {known}"},
    "cart.bad_segments": {"en": "the number of segments must be between 1 and {max}, not {n}",
                          "mk": "бројот на сегменти мора да е меѓу 1 и {max}, а не {n}"},
    "cart.bad_time": {"en": "a time step needs Δt > 0 and t_f > 0 (got Δt = {dt:.6g}, t_f = {tf:.6g})",
                      "mk": "временскиот чекор бара Δt > 0 и t_f > 0 (дадено Δt = {dt:.6g}, t_f = {tf:.6g})"},
    "cart.target_shape": {"en": "a point of the path is x,y or x,y,z or a 4x4 pose, not shape {shape}",
                          "mk": "точка од патот е x,y или x,y,z или положба 4x4, а не облик {shape}"},
    "cart.mixed_targets": {"en": "the start and the end must be of one kind (two points or two poses)",
                           "mk": "почетокот и крајот мора да се од ист вид (две точки или две положби)"},
    "cart.arc_collinear": {"en": "the three points of the arc lie on one line: no circle passes through them",
                           "mk": "трите точки на лакот лежат на една права: низ нив не минува кружница"},
    "cart.bad_branch": {"en": "branch {k} does not exist: the start has {n} IK solution(s)",
                        "mk": "гранката {k} не постои: почетокот има {n} решение(ија) на инверзната кинематика"},
    "cart.out_of_reach": {"en": "the point is out of reach", "mk": "точката е надвор од дофатот"},
    "cart.unreachable": {"en": "{n} of {total} points are outside the workspace (no IK solution): points {points}",
                         "mk": "{n} од {total} точки се надвор од работниот простор (нема решение на инверзната "
                               "кинематика): точки {points}"},
    "cart.jump": {"en": "joint jump at point {i}: {joint} steps {step:deg} (more than {limit:deg}); "
                        "condition of J {cond:.3g}, manipulability {w:.3g}",
                  "mk": "скок во зглобот во точката {i}: {joint} се менува за {step:deg} (повеќе од {limit:deg}); "
                        "условеност на J {cond:.3g}, манипулабилност {w:.3g}"},
    "cart.near_singular": {"en": "near a singularity (condition of J above {limit:.3g}) at points {points}",
                           "mk": "близу сингуларитет (условеност на J над {limit:.3g}) во точките {points}"},
    "cart.nothing_reachable": {"en": "none of the {n} points of the path is reachable",
                               "mk": "ниту една од {n}-те точки на патот не е достижна"},
    "cart.differential_singular": {"en": "not reached: J is singular at point {i}",
                                   "mk": "не е достигната: J е сингуларна во точката {i}"},
    "cart.differential_stopped": {"en": "the differential method stops at point {i}: J is singular there (D_q = J⁻¹D "
                                        "does not exist)",
                                  "mk": "диференцијалниот метод застанува во точката {i}: таму J е сингуларна "
                                        "(D_q = J⁻¹D не постои)"},
    "taylor.bad_eps": {"en": "the tolerance ε must be a positive number, not {eps:.6g}",
                       "mk": "толеранцијата ε мора да е позитивен број, а не {eps:.6g}"},
    "taylor.bad_depth": {"en": "the recursion depth must be between 0 and {max}, not {depth}",
                         "mk": "длабочината на рекурзијата мора да е меѓу 0 и {max}, а не {depth}"},
    "taylor.end_unreachable": {"en": "the end of the line cannot be reached on the start's branch",
                               "mk": "крајот на правата не може да се достигне во гранката на почетокот"},
    "taylor.midpoint_unreachable": {"en": "the Cartesian midpoint at s = {s:.6g} is out of reach: its segment is "
                                          "not subdivided",
                                    "mk": "Декартовата средна точка при s = {s:.6g} е надвор од дофатот: нејзиниот "
                                          "сегмент не се дели"},
    "taylor.depth_limit": {"en": "the depth limit {depth} stopped {n} segment(s) still above ε = {eps:.6g} "
                                 "(largest deviation {worst:.4g})",
                           "mk": "границата на длабочината {depth} запре {n} сегмент(и) сѐ уште над ε = {eps:.6g} "
                                 "(најголемо отстапување {worst:.4g})"},
    # ---- trajectories: LSPB and synchronised joints (robocalc/core/lspb.py, joint_sync.py; issue 12)
    "lspb.one_of": {"en": "give exactly one of the cruise velocity ω (--omega), the blend time t_b (--tb) or the "
                          "blend acceleration a (--acc)",
                    "mk": "задајте точно едно од: брзината на линеарниот сегмент ω (--omega), времето на "
                          "спојување t_b (--tb) или забрзувањето на спојувањето a (--acc)"},
    "lspb.bad_tf": {"en": "t_f must be positive (the motion starts at t = 0), not {tf}",
                    "mk": "t_f мора да е позитивно (движењето почнува при t = 0), а не {tf}"},
    "lspb.no_motion": {"en": "q_i = q_f = {q}: there is no motion to plan",
                       "mk": "q_i = q_f = {q}: нема движење за планирање"},
    "lspb.bad_omega": {"en": "ω = {omega} is no valid cruise velocity: it needs the sign of q_f − q_i and "
                             "|q_f − q_i|/t_f < |ω| ≤ 2|q_f − q_i|/t_f, here the sign of {d} and {lo} < |ω| ≤ {hi} (0 < t_b ≤ t_f/2)",
                       "mk": "ω = {omega} не е дозволена брзина на линеарниот сегмент: треба знакот на q_f − q_i и "
                             "|q_f − q_i|/t_f < |ω| ≤ 2|q_f − q_i|/t_f, тука знакот на {d} и {lo} < |ω| ≤ {hi} (0 < t_b ≤ t_f/2)"},
    "lspb.bad_tb": {"en": "t_b = {tb} is no valid blend time: it needs 0 < t_b ≤ t_f/2 = {hi}",
                    "mk": "t_b = {tb} не е дозволено време на спојување: треба 0 < t_b ≤ t_f/2 = {hi}"},
    "lspb.bad_acc": {"en": "a = {acc} is too small a blend acceleration: it needs a ≥ 4|q_f − q_i|/t_f² = {lo}",
                     "mk": "a = {acc} е премало забрзување на спојувањето: треба a ≥ 4|q_f − q_i|/t_f² = {lo}"},
    "lspb.bad_max_acc": {"en": "the acceleration limit must be positive, not {limit}",
                         "mk": "границата на забрзувањето мора да е позитивна, а не {limit}"},
    "lspb.acc_limit": {"en": "the blend acceleration |q̈| = {acc} exceeds the limit {limit}: no such LSPB; with this "
                             "limit the motion needs t_f ≥ {tf_min} (t_b = t_f/2)",
                       "mk": "забрзувањето на спојувањето |q̈| = {acc} ја надминува границата {limit}: нема таква "
                             "траекторија; со оваа граница движењето бара t_f ≥ {tf_min} (t_b = t_f/2)"},
    "lspb.no_linear": {"en": "t_b = t_f/2 = {tb}: the two blends meet, there is no linear segment "
                             "(a triangular velocity profile)",
                       "mk": "t_b = t_f/2 = {tb}: двете спојувања се допираат, нема линеарен сегмент "
                             "(триаголен профил на брзината)"},
    "lspb.inexact_root": {"en": "a square root is irrational here: the coefficients are decimals, not fractions",
                          "mk": "тука квадратниот корен е ирационален: коефициентите се децимални, а не дропки"},
    "lspb.via_count": {"en": "LSPB through via points needs the start, at least one via point and the goal, "
                             "not {n} point(s)",
                       "mk": "LSPB низ меѓуточки бара почетна точка, барем една меѓуточка и крајна точка, "
                             "а не {n} точка(и)"},
    "lspb.via_durations": {"en": "{n} segment durations are needed (one between each two points), got {got}",
                           "mk": "потребни се {n} времиња на сегментите (по едно меѓу секои две точки), дадени се {got}"},
    "lspb.via_accs": {"en": "give one blend acceleration, or one per point ({n}), not {got}",
                      "mk": "задајте едно забрзување на спојувањата или по едно за секоја точка ({n}), а не {got}"},
    "lspb.via_bad_duration": {"en": "segment {k}: its duration must be positive, not {td}",
                              "mk": "сегмент {k}: времето мора да е позитивно, а не {td}"},
    "lspb.via_bad_acc": {"en": "point {k}: the blend acceleration |q̈| must be positive, not {acc}",
                         "mk": "точка {k}: забрзувањето на спојувањето |q̈| мора да е позитивно, а не {acc}"},
    "lspb.via_acc_small": {"en": "point {k}: the blend acceleration {acc} is too small for its segment: "
                                 "it needs |q̈| ≥ {lo}",
                           "mk": "точка {k}: забрзувањето на спојувањето {acc} е премало за нејзиниот сегмент: "
                                 "треба |q̈| ≥ {lo}"},
    "lspb.via_overlap": {"en": "segment {k}: the blends overlap (linear time {t} < 0): raise the blend "
                               "accelerations or lengthen the segment",
                         "mk": "сегмент {k}: спојувањата се преклопуваат (време на линеарниот дел {t} < 0): "
                               "зголемете ги забрзувањата на спојувањата или продолжете го сегментот"},
    "lspb.via_acc_limit": {"en": "point {k}: the blend acceleration {acc} exceeds the limit {limit}",
                           "mk": "точка {k}: забрзувањето на спојувањето {acc} ја надминува границата {limit}"},
    "sync.lengths": {"en": "the start has {n} joint values and the goal {m}",
                     "mk": "почетокот има {n} вредности на зглобови, а целта {m}"},
    "sync.bad_vmax": {"en": "the speed limit must be positive, not {v}",
                      "mk": "границата на брзината мора да е позитивна, а не {v}"},
    "sync.bad_tb": {"en": "t_b = {tb} is no valid blend time here: every moving joint must reach v_max, "
                          "0 < t_b ≤ min|Δq_i|/v_max = {hi}",
                    "mk": "t_b = {tb} тука не е дозволено време на спојување: секој зглоб што се движи мора да "
                          "ја достигне v_max, 0 < t_b ≤ min|Δq_i|/v_max = {hi}"},
    "sync.no_motion": {"en": "no joint moves: there is no motion to plan",
                       "mk": "ниту еден зглоб не се движи: нема движење за планирање"},
    # ---- trajectories: boundary conditions and one polynomial per joint (core/boundary_conditions.py,
    # joint_polynomials.py; issue 12 items 1-2)
    "bc.no_conditions": {"en": "no boundary conditions given", "mk": "не се дадени гранични услови"},
    "bc.bad_order": {"en": "a derivative order and a degree are whole numbers ≥ 0",
                     "mk": "редот на изводот и степенот се цели броеви ≥ 0"},
    "bc.none": {"en": "no polynomial up to degree {degree} meets the conditions (two of them contradict each other)",
                "mk": "ниеден полином до степен {degree} не ги исполнува условите (два од нив си противречат)"},
    "bc.impossible": {"en": "impossible at degree {degree}: rank A = {rank}, rank [A|b] = {rank_aug}, so A·a = b has no solution",
                      "mk": "невозможно со степен {degree}: rank A = {rank}, rank [A|b] = {rank_aug}, па A·a = b нема решение"},
    "bc.constant_derivative": {"en": "a polynomial of degree {degree} has a constant {what} = {term}",
                               "mk": "полином од степен {degree} има константно {what} = {term}"},
    "bc.zero_derivative": {"en": "a polynomial of degree {degree} has {what} ≡ 0",
                           "mk": "полином од степен {degree} има {what} ≡ 0"},
    "bc.forced": {"en": "{given} force {what} = {forced}, but the data ask for {value}",
                  "mk": "{given} наметнуваат {what} = {forced}, а податоците бараат {value}"},
    "bc.minimum_is": {"en": "the lowest degree that meets all the conditions is {degree}",
                      "mk": "најнискиот степен што ги исполнува сите услови е {degree}"},
    "bc.not_unique": {"en": "not unique at degree {degree}: rank A = {rank} < {n} coefficients, {free} free "
                            "direction(s); the polynomial shown sets them to 0",
                      "mk": "не е единствен со степен {degree}: rank A = {rank} < {n} коефициенти, {free} слободни "
                            "насоки; прикажаниот полином ги става на 0"},
    "bc.symbolic_generic": {"en": "the symbols are taken as generic (every pivot of the elimination non-zero, e.g. t_f ≠ t_i)",
                            "mk": "симболите се земаат општо (секој пивот на елиминацијата е ненулти, на пр. t_f ≠ t_i)"},
    "traj.bad_bound": {"en": "the bound {what} must be positive", "mk": "границата {what} мора да е позитивна"},
    "traj.no_motion": {"en": "q_f = q_0: the joint does not move, any duration keeps q̈ = 0",
                       "mk": "q_f = q_0: зглобот не се движи, секое времетраење дава q̈ = 0"},
    # ---- trajectories: via points and piecewise systems (robocalc/core/via_points.py, piecewise.py; issue 12)
    "via.bad_rule": {"en": "the velocity rule is one of {rules}, not {rule!r}",
                     "mk": "правилото за брзините е едно од {rules}, а не {rule!r}"},
    "via.lengths": {"en": "{n} times but {m} values: one value per via point",
                    "mk": "{n} времиња, а {m} вредности: по една вредност за секоја меѓуточка"},
    "via.points": {"en": "{n} points: give between 2 and {max}", "mk": "{n} точки: дајте меѓу 2 и {max}"},
    "via.times": {"en": "the times must increase: {a} is followed by {b}",
                  "mk": "времињата мора да растат: по {a} следи {b}"},
    "via.velocities": {"en": "the rule 'given' needs one velocity per point ({n}), got {got}",
                       "mk": "правилото 'given' бара по една брзина за секоја точка ({n}), дадени се {got}"},
    "pw.unique": {"en": "{rows} equations, {unknowns} unknowns, rank {rank}: one solution",
                  "mk": "{rows} равенки, {unknowns} непознати, ранг {rank}: едно решение"},
    "pw.not_unique": {"en": "{rows} equations, {unknowns} unknowns, rank {rank} = rank [M | b]: consistent, "
                            "but not unique ({free} free coefficients)",
                      "mk": "{rows} равенки, {unknowns} непознати, ранг {rank} = ранг [M | b]: согласен, "
                            "но решението не е единствено ({free} слободни коефициенти)"},
    "pw.inconsistent": {"en": "{rows} equations, {unknowns} unknowns, rank {rank} < rank [M | b] = {rank_aug}: "
                              "no solution",
                        "mk": "{rows} равенки, {unknowns} непознати, ранг {rank} < ранг [M | b] = {rank_aug}: "
                              "нема решение"},
    "pw.symbolic_samples": {"en": "symbolic data: the coefficients are shown, but a table or a plot needs numbers",
                            "mk": "симболички податоци: коефициентите се прикажани, но табела или график бараат броеви"},
    "pw.bad_segment": {"en": "segment {seg} does not exist (there are {n})",
                       "mk": "сегментот {seg} не постои (ги има {n})"},
    "pw.bad_shape": {"en": "{n} segment degrees but {m} durations", "mk": "{n} степени на сегменти, а {m} времетраења"},
    "pw.bad_degree": {"en": "a segment degree must be between 0 and {max}, not {degree}",
                      "mk": "степенот на сегмент мора да е меѓу 0 и {max}, а не {degree}"},
    "pw.bad_vias": {"en": "{n} via positions are needed, got {got}", "mk": "потребни се {n} меѓуположби, дадени се {got}"},
    "pw.row7": {"en": "row 7 of (5.49) is printed with τ1f² where τ2f² belongs: corrected here",
                "mk": "редот 7 од (5.49) е отпечатен со τ1f² наместо τ2f²: овде е поправен"},
    "pw.vias_outputs": {"en": "as in (5.48), the via positions are not imposed (b has zeros there): they are outputs",
                        "mk": "како во (5.48), меѓуположбите не се зададени (b има нули таму): тие се резултат"},
    "pw.known_vias_323": {"en": "known via positions imposed on 3-2-3: 13 equations for 11 unknowns, no solution in "
                                "general (use 4-3-4 or 3-5-3)",
                          "mk": "зададени меѓуположби кај 3-2-3: 13 равенки за 11 непознати, во општ случај нема "
                                "решение (користете 4-3-4 или 3-5-3)"},
    "pw.not_in_book": {"en": "the {scheme} scheme with known via positions is not in the book (it only names 3-5-3)",
                       "mk": "шемата {scheme} со зададени меѓуположби не е во книгата (таа само ја споменува 3-5-3)"},
    # ---- orientation: near gimbal lock (robocalc/core/euler.py, issue 8)
    "euler.near_gimbal": {
        "en": "near gimbal lock ({mid} ≈ {locked:deg}): both branches rebuild R, and approach the family "
              "{combo} = {value:deg}, where only the {kind:term} is determined",
        "mk": "близу сингуларитет на координатите ({mid} ≈ {locked:deg}): двете гранки ја даваат R и се "
              "приближуваат кон фамилијата {combo} = {value:deg}, каде е определен само {kind:term}"},
}


def deg_text(x: float) -> str:
    """An angle in radians as the core's labels show it: 30°, −45.5°, 0°."""
    d = math.degrees(float(x))
    s = f"{d:.6f}".rstrip("0").rstrip(".")
    return ("0" if s in ("-0", "") else s.replace("-", "−")) + "°"


class _Formatter(string.Formatter):
    def __init__(self, lang: str):
        self.lang = lang

    def format_field(self, value: Any, format_spec: str) -> str:
        if isinstance(value, Note):
            return render(value, self.lang)
        if isinstance(value, (list, tuple)) and value and all(isinstance(v, Note) for v in value):
            return "; ".join(render(v, self.lang) for v in value)
        if format_spec == "deg":
            return deg_text(value)
        if format_spec == "term":
            return render(Note(f"term.{value}"), self.lang)
        return super().format_field(value, format_spec)


def _lang(lang: str | None) -> str:
    if lang:
        return lang
    from robocalc import i18n

    return i18n.get_lang()


def render(item: Note | str | None, lang: str | None = None) -> str:
    """The text of a note (or a plain string, unchanged) in ``lang`` (default: the current one)."""
    if item is None:
        return ""
    if not isinstance(item, Note):
        return str(item)
    lang = _lang(lang)
    if item.code == "joined":
        return "; ".join(render(p, lang) for p in item.fields["parts"])
    entry = CATALOGUE.get(item.code)
    if entry is None:
        # a bug (tests/test_messages.py requires every code), but never a crash in front of a user
        return item.code + ("(" + ", ".join(f"{k}={v}" for k, v in item.fields.items()) + ")"
                            if item.fields else "")
    template = entry.get(lang) or entry["en"]
    return _Formatter(lang).format(template, **item.fields)


def template_fields(template: str) -> set[str]:
    """The field names a template uses."""
    return {f.split(".")[0].split("[")[0] for _, f, _, _ in string.Formatter().parse(template) if f}


def problems(codes: Iterable[str] | None = None) -> list[str]:
    """Codes missing a language, or whose languages use different fields (for the tests)."""
    out = []
    for code in (codes if codes is not None else CATALOGUE):
        entry = CATALOGUE.get(code)
        if entry is None:
            out.append(f"{code}: not in the catalogue")
            continue
        missing = [lg for lg in LANGUAGES if not entry.get(lg)]
        if missing:
            out.append(f"{code}: no {', '.join(missing)}")
        elif len({frozenset(template_fields(entry[lg])) for lg in LANGUAGES}) > 1:
            out.append(f"{code}: the languages use different fields")
    return out
