#!/usr/bin/env python3
"""Writes the hand-made OSM scenes used by the image tests (run once; output is committed).

Coordinates are offsets in metres from (50.0 N, 6.0 E), converted with a local
equirectangular approximation, which is plenty for scenes a few hundred metres wide."""
import math

LAT0, LON0 = 50.0, 6.0
M_PER_DEG_LAT = 111_132.0
M_PER_DEG_LON = 111_320.0 * math.cos(math.radians(LAT0))


class Osm:
    def __init__(self):
        self.nodes, self.ways, self.relations = [], [], []
        self.next_node, self.next_way = 1, 1

    def node(self, x, y, tags=None):
        nid = self.next_node
        self.next_node += 1
        self.nodes.append((nid, LAT0 + y / M_PER_DEG_LAT, LON0 + x / M_PER_DEG_LON, tags or {}))
        return nid

    def way(self, pts, tags, wid=None):
        ids = [self.node(x, y) for x, y in pts]
        wid = wid or self.next_way
        self.next_way = max(self.next_way, wid) + 1
        self.ways.append((wid, ids + [ids[0]], tags))
        return wid

    def line(self, refs, tags, wid=None):
        """An open way over node ids (shared nodes make junctions) or (x, y) points."""
        ids = [r if isinstance(r, int) else self.node(*r) for r in refs]
        wid = wid or self.next_way
        self.next_way = max(self.next_way, wid) + 1
        self.ways.append((wid, ids, tags))
        return wid

    def relation(self, rid, members, tags):
        self.relations.append((rid, members, tags))

    def write(self, path):
        def tags_xml(tags, indent):
            return "".join(f'{indent}<tag k="{k}" v="{v}"/>\n' for k, v in tags.items())
        with open(path, "w") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6" generator="polis tests">\n')
            f.write(f'  <bounds minlat="{LAT0 - 0.003}" minlon="{LON0 - 0.004}" maxlat="{LAT0 + 0.003}" maxlon="{LON0 + 0.004}"/>\n')
            for nid, lat, lon, tags in self.nodes:
                if tags:
                    f.write(f'  <node id="{nid}" version="1" lat="{lat:.8f}" lon="{lon:.8f}">\n{tags_xml(tags, "    ")}  </node>\n')
                else:
                    f.write(f'  <node id="{nid}" version="1" lat="{lat:.8f}" lon="{lon:.8f}"/>\n')
            for wid, nds, tags in self.ways:
                f.write(f'  <way id="{wid}" version="1">\n')
                f.writelines(f'    <nd ref="{n}"/>\n' for n in nds)
                f.write(tags_xml(tags, "    ") + "  </way>\n")
            for rid, members, tags in self.relations:
                f.write(f'  <relation id="{rid}" version="1">\n')
                f.writelines(f'    <member type="way" ref="{ref}" role="{role}"/>\n' for ref, role in members)
                f.write(tags_xml(tags, "    ") + "  </relation>\n")
            f.write("</osm>\n")


def rect(cx, cy, w, h):
    return [(cx - w / 2, cy - h / 2), (cx + w / 2, cy - h / 2), (cx + w / 2, cy + h / 2), (cx - w / 2, cy + h / 2)]


def roof_gallery():
    shapes = ["flat", "gabled", "hipped", "half-hipped", "pyramidal", "skillion", "gambrel",
              "mansard", "saltbox", "dome", "onion", "round", "cone"]
    osm = Osm()
    for i, shape in enumerate(shapes):
        col, row = i % 5, i // 5
        cx, cy = (col - 2) * 26.0, (1 - row) * 26.0
        if shape in ("dome", "onion", "cone"):
            pts = [(cx + 7 * math.cos(a * math.pi / 8), cy + 7 * math.sin(a * math.pi / 8)) for a in range(16)]
        elif shape == "pyramidal":
            pts = rect(cx, cy, 13, 13)
        else:
            pts = rect(cx, cy, 16, 10)
        tags = {"building": "yes", "building:levels": "2", "roof:shape": shape,
                "roof:height": "6" if shape not in ("flat",) else "0",
                "building:colour": "#e8dcc4", "roof:colour": "#a0402a" if i % 2 == 0 else "#5a6470"}
        if shape == "skillion":
            tags["roof:direction"] = "180"
        osm.way(pts, tags)
    # An L-shaped hipped roof: the straight-skeleton case a rectangle cannot show.
    l_shape = [(30, -36), (52, -36), (52, -28), (38, -28), (38, -14), (30, -14)]
    osm.way(l_shape, {"building": "house", "roof:shape": "hipped", "roof:height": "5", "building:levels": "2"})
    return osm


def block():
    osm = Osm()
    # A perimeter block with a courtyard (multipolygon with a hole).
    outer = osm.way([(-40, -30), (40, -30), (40, 30), (-40, 30)], {}, wid=100)
    inner = osm.way([(-28, -18), (28, -18), (28, 18), (-28, 18)], {}, wid=101)
    osm.relation(1, [(outer, "outer"), (inner, "inner")],
                 {"type": "multipolygon", "building": "apartments", "building:levels": "5",
                  "roof:shape": "flat", "building:colour": "beige"})
    # A church with parts: the outline must not be drawn, the nave and tower must.
    osm.way([(50, -20), (90, -20), (90, 0), (50, 0)], {"building": "church", "height": "30"}, wid=200)
    osm.way([(50, -20), (78, -20), (78, 0), (50, 0)],
            {"building:part": "yes", "height": "18", "roof:shape": "gabled", "roof:height": "7",
             "building:colour": "#c8b89a", "roof:colour": "#4a5058"}, wid=201)
    osm.way([(78, -18), (90, -18), (90, -2), (78, -2)],
            {"building:part": "yes", "height": "42", "min_height": "0", "roof:shape": "pyramidal",
             "roof:height": "12", "building:colour": "#c8b89a", "roof:colour": "#4a5058"}, wid=202)
    # Row houses with colours by name and hex, heights in feet and with a comma.
    for i, (colour, h) in enumerate([("red", "36 ft"), ("#8fbc8f", "10,5"), ("lightblue", "12 m"),
                                     ("white", "40'"), ("orange", "13")]):
        x0 = -40 + i * 12
        osm.way([(x0, 40), (x0 + 12, 40), (x0 + 12, 52), (x0, 52)],
                {"building": "house", "height": h, "roof:shape": "gabled", "roof:height": "4",
                 "building:colour": colour}, wid=300 + i)
    return osm


def bad_input():
    """Each bad element must produce a warning naming it; the good buildings still render."""
    osm = Osm()
    osm.way(rect(-20, 0, 12, 10), {"building": "yes", "height": "10"}, wid=1)
    osm.way(rect(0, 0, 12, 10), {"building": "yes", "height": "-5"}, wid=2)
    osm.way(rect(20, 0, 12, 10), {"building": "yes", "height": "99999"}, wid=3)
    osm.way(rect(0, 20, 12, 10), {"building": "yes", "height": "tall", "roof:shape": "many"}, wid=4)
    # Bow-tie: self-intersecting ring.
    osm.way([(-30, 30), (-18, 42), (-18, 30), (-30, 42)], {"building": "yes"}, wid=5)
    # References nodes that are not in the file.
    osm.ways.append((6, [900001, 900002, 900003, 900001], {"building": "yes"}))
    osm.way(rect(20, 20, 12, 10), {"building": "yes", "building:levels": "3", "building:colour": "notacolour"}, wid=7)
    return osm


def streets():
    """Ground layers in one small scene: a crossroads with traffic signals, a T-junction, a zebra
    crossing, sidewalks, a park multipolygon with a hole, a river under a bridge, residential
    land use under everything, and a few buildings for scale."""
    osm = Osm()
    osm.way(rect(0, 0, 250, 190), {"landuse": "residential"}, wid=1)
    # Secondary road west-east with sidewalks; the crossroads at x=-40 carries traffic signals,
    # the T-junction is at x=50, the zebra crossing at x=10.
    cross = osm.node(-40, 0, {"highway": "traffic_signals"})
    zebra = osm.node(10, 0, {"highway": "crossing", "crossing": "zebra"})
    tee = osm.node(50, 0)
    osm.line([(-120, 0), cross, zebra, tee, (120, 0)],
             {"highway": "secondary", "lanes": "2", "sidewalk": "both", "name": "Hauptstraße"},
             wid=10)
    # Residential road south-north through the crossroads, over the river on a bridge.
    north, bridge_s, bridge_n = osm.node(-40, 90), osm.node(-40, 45), osm.node(-40, 80)
    osm.line([(-40, -90), cross, bridge_s], {"highway": "residential"}, wid=11)
    osm.line([bridge_s, bridge_n], {"highway": "residential", "bridge": "yes", "layer": "1"}, wid=12)
    osm.line([bridge_n, north], {"highway": "residential"}, wid=13)
    # Tertiary branch north from the T-junction, ending short of the river.
    osm.line([tee, (50, 40)], {"highway": "tertiary", "sidewalk": "right"}, wid=14)
    osm.line([(10, -14), zebra, (10, 14)],
             {"highway": "footway", "footway": "crossing", "crossing": "zebra"}, wid=15)
    # Park south of the road: a multipolygon whose hole holds a pavilion; a path through it.
    outer = osm.way([(-5, -85), (105, -85), (105, -22), (-5, -22)], {}, wid=20)
    inner = osm.way([(30, -68), (30, -42), (65, -42), (65, -68)], {}, wid=21)
    osm.relation(2, [(outer, "outer"), (inner, "inner")],
                 {"type": "multipolygon", "leisure": "park", "name": "Stadtpark"})
    osm.way(rect(47.5, -55, 14, 10), {"building": "yes", "height": "5", "roof:shape": "pyramidal",
                                      "roof:height": "3", "roof:colour": "#5a6470"}, wid=22)
    osm.line([(10, -14), (10, -30), (80, -30), (100, -75)], {"highway": "footway"}, wid=23)
    # River west-east across the north, 14 m wide.
    osm.line([(-130, 55), (-40, 62), (40, 68), (130, 64)], {"waterway": "river", "width": "14"},
             wid=30)
    # Buildings in the blocks beside the roads.
    for i, (cx, cy, h) in enumerate([(-85, 25, 12), (-85, -30, 9), (0, 28, 15), (85, 25, 10),
                                     (-90, -70, 6)]):
        osm.way(rect(cx, cy, 30, 18), {"building": "apartments", "height": str(h),
                                        "roof:shape": "gabled" if i % 2 else "flat",
                                        "roof:height": "4" if i % 2 else "0",
                                        "building:colour": "#d8cbb0"}, wid=40 + i)
    return osm


def trees():
    """Mapped trees with height, girth and leaf type, a tree row, and a small wood with a
    clearing (a multipolygon with an inner ring) beside one house."""
    osm = Osm()
    osm.way(rect(-25, 20, 14, 10), {"building": "house", "height": "7", "roof:shape": "gabled",
                                    "roof:height": "3"}, wid=1)
    osm.node(-10, 0, {"natural": "tree", "height": "14", "leaf_type": "broadleaved"})
    osm.node(0, 4, {"natural": "tree", "circumference": "0.9"})
    osm.node(10, -2, {"natural": "tree", "genus": "Pinus", "height": "12"})
    osm.node(-20, -8, {"natural": "tree", "species": "Picea abies", "height": "6"})
    osm.node(18, 8, {"natural": "tree"})
    osm.line([(-40, -20), (40, -20)], {"natural": "tree_row", "height": "9"}, wid=2)
    outer = osm.way([(15, 15), (55, 15), (55, 50), (15, 50)], {}, wid=3)
    inner = osm.way([(28, 26), (28, 38), (42, 38), (42, 26)], {}, wid=4)
    osm.relation(5, [(outer, "outer"), (inner, "inner")], {"type": "multipolygon",
                                                            "natural": "wood"})
    return osm


def furniture():
    """An east-west street with lamps, a bench, a post box, a phone, a waste basket, bollards, a
    hydrant, traffic signals (one for the backward direction) and two bus stops, one with a
    shelter, beside a house."""
    osm = Osm()
    osm.way(rect(0, 22, 16, 10), {"building": "house", "height": "8"}, wid=1)
    osm.line([(-60, 0), (0, 0), (60, 0)], {"highway": "residential", "name": "Teststrasse"}, wid=2)
    for x in (-24, 0, 24):
        osm.node(x, 6, {"highway": "street_lamp"})
    osm.node(-10, 5, {"amenity": "bench"})
    osm.node(-6, 5, {"amenity": "waste_basket"})
    osm.node(6, 5, {"amenity": "post_box"})
    osm.node(10, -6, {"amenity": "telephone"})
    osm.node(-4, -5, {"barrier": "bollard"})
    osm.node(-2, -5, {"barrier": "bollard"})
    osm.node(14, -5, {"emergency": "fire_hydrant"})
    osm.node(18, 5, {"highway": "traffic_signals", "traffic_signals:direction": "forward"})
    osm.node(18, -5, {"highway": "traffic_signals", "traffic_signals:direction": "backward"})
    osm.node(-18, -6, {"highway": "bus_stop", "shelter": "yes"})
    osm.node(-28, 5, {"highway": "bus_stop"})
    return osm


def facades():
    """A street of buildings, one per facade grammar, their fronts facing south onto the street:
    apartments with two entrances (one main), a bakery, an office, a warehouse with a loading
    door, a garage, a church and a plain brick building."""
    osm = Osm()

    def building(x0, width, depth, tags, entrances=()):
        # Counter-clockwise: the south wall (the front) runs west to east first.
        pts = [(x0, 0)]
        for u, kind in entrances:
            pts.append((x0 + u, 0, {"entrance": kind}))
        pts += [(x0 + width, 0), (x0 + width, depth), (x0, depth)]
        ids = [osm.node(*p) for p in pts]
        wid = osm.next_way
        osm.next_way += 1
        osm.ways.append((wid, ids + [ids[0]], tags))

    building(-60, 18, 12, {"building": "apartments", "building:levels": "4", "roof:shape": "flat"},
             entrances=[(4.5, "main"), (13.5, "service")])
    building(-40, 12, 12, {"building": "yes", "building:levels": "3", "shop": "bakery",
                           "roof:shape": "flat"})
    building(-26, 16, 14, {"building": "office", "building:levels": "5", "roof:shape": "flat"})
    building(-8, 20, 16, {"building": "warehouse", "height": "8", "roof:shape": "flat"},
             entrances=[(10, "service")])
    building(14, 6, 6, {"building": "garage", "height": "3", "roof:shape": "flat"},
             entrances=[(3, "yes")])
    building(22, 14, 24, {"building": "church", "height": "16", "roof:shape": "flat"},
             entrances=[(7, "main")])
    building(38, 10, 10, {"building": "yes", "building:levels": "2", "building:material": "brick",
                          "roof:shape": "flat"})
    osm.line([(-80, -8), (60, -8)], {"highway": "residential", "name": "Fassadenstrasse"})
    return osm


if __name__ == "__main__":
    roof_gallery().write("scene_roof_gallery.osm")
    block().write("scene_block.osm")
    bad_input().write("scene_bad_input.osm")
    streets().write("scene_streets.osm")
    trees().write("scene_trees.osm")
    furniture().write("scene_furniture.osm")
    facades().write("scene_facades.osm")
