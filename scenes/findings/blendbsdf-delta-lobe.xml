<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3.9.1's blendbsdf biases the samples of a delta lobe. A sphere, half ideal
     mirror and half diffuse (reflectance 0.5), under a uniform environment of radiance
     1, seen with one bounce: every pixel is on the sphere and has radiance exactly
     0.5 * 1 + 0.5 * 0.5 = 0.75. Mitsuba renders about 0.69.
     mitsuba blendbsdf-delta-lobe.xml -->
<scene version="3.0.0">
    <default name="spp" value="1024"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="10"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="8"/>
            <integer name="height" value="8"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <bsdf type="blendbsdf">
            <float name="weight" value="0.5"/>
            <bsdf type="conductor">
                <string name="material" value="none"/>
            </bsdf>
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.5"/>
            </bsdf>
        </bsdf>
    </shape>

    <emitter type="constant">
        <rgb name="radiance" value="1"/>
    </emitter>
</scene>
