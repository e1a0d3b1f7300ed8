<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3.9.1's batch sensor does not give its nested sensors the scene, so a
     distant sensor in a batch has no scene bounds and starts its rays on its target
     instead of outside the scene. A diffuse sphere (reflectance 0.5) under a uniform
     environment of radiance 1, one bounce; the distant sensor looks down at the
     sphere's centre: it must see the sphere's top, radiance exactly 0.5 (as the same
     sensor outside a batch does). In the batch its rays start at the centre, inside
     the sphere, and see the inside of its one-sided surface: 0.
     mitsuba distant-in-batch.xml -->
<scene version="3.0.0">
    <default name="spp" value="1024"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="batch">
        <sensor type="distant">
            <vector name="direction" value="0, 0, -1"/>
            <point name="target" value="0, 0, 1"/>
            <film type="hdrfilm">
                <integer name="width" value="1"/>
                <integer name="height" value="1"/>
                <rfilter type="box"/>
            </film>
        </sensor>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="1"/>
            <integer name="height" value="1"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <point name="center" value="0, 0, 1"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>

    <emitter type="constant">
        <rgb name="radiance" value="1"/>
    </emitter>
</scene>
